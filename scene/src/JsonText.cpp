#include "JsonText.hpp"

#include <algorithm>
#include <set>
#include <vector>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/Limits.hpp"

namespace phongdiff::scene::detail {

namespace {

using nlohmann::json;

const std::string& tooDeep() {
  static const std::string kWhat =
      "expected JSON nested at most " + std::to_string(limits::kMaxJsonDepth) + " deep";
  return kWhat;
}

// "line L, column C" of the byte at `offset` (0-based) of `text`.
std::string lineColumn(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Brackets outside strings; malformed text is left to the parser, which names it.
void checkTextDepth(const std::string& text, const std::string& file) {
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;  // the escaped character cannot end the string
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limits::kMaxJsonDepth)
        throw core::InputError(file, lineColumn(text, i), tooDeep());
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

// The JSON path of each open object or array and the keys seen in each open object,
// kept from the parser's events (the callback sees every key before its value).
class KeyTracker {
 public:
  explicit KeyTracker(const std::string& file) : file_(file) {}

  bool operator()(int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start: {
        std::string path = childPath();
        open_.push_back({event == json::parse_event_t::object_start, std::move(path), 0, {}, {}});
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!open_.empty()) open_.pop_back();
        break;
      case json::parse_event_t::key: {
        Open& top = open_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second)
          throw core::InputError(file_, top.path + "/" + top.key,
                                 "duplicate key (given twice in one object)");
        break;
      }
      case json::parse_event_t::value:
        if (!open_.empty() && !open_.back().object) ++open_.back().count;
        break;
    }
    return true;
  }

 private:
  struct Open {
    bool object;
    std::string path;
    std::size_t count;  // array elements seen
    std::string key;    // the object's current key
    std::set<std::string> keys;
  };

  // The path of a container that starts now, inside the innermost open one.
  std::string childPath() {
    if (open_.empty()) return "";
    Open& top = open_.back();
    return top.path + "/" + (top.object ? top.key : std::to_string(top.count++));
  }

  const std::string& file_;
  std::vector<Open> open_;
};

}  // namespace

json parseSceneText(const std::string& text, const std::string& file) {
  checkTextDepth(text, file);
  try {
    KeyTracker keys(file);  // one tracker; the parser copies the callback it is given
    return json::parse(text, [&keys](int depth, json::parse_event_t event, json& parsed) {
      return keys(depth, event, parsed);
    });
  } catch (const json::parse_error& e) {
    // nlohmann reports a 1-based byte offset; people want line and column.
    std::string detail = e.what();
    if (const std::size_t p = detail.find("syntax error"); p != std::string::npos)
      detail = detail.substr(p);
    throw core::InputError(file, lineColumn(text, e.byte == 0 ? 0 : e.byte - 1),
                           "malformed JSON (" + detail + ")");
  } catch (const json::exception& e) {
    // Number overflow ("1e400"): nlohmann names the token but not where it is.
    const std::string what = e.what();
    const std::size_t q = what.find('\'');
    const std::size_t q2 = q == std::string::npos ? q : what.find('\'', q + 1);
    std::string place;
    if (q2 != std::string::npos) {
      const std::size_t at = text.find(what.substr(q + 1, q2 - q - 1));
      if (at != std::string::npos) place = lineColumn(text, at);
    }
    throw core::InputError(file, place,
                           "expected a finite number (" + what.substr(what.find(']') + 2) + ")");
  }
}

void checkJsonDepth(const json& doc, const std::string& file) {
  if (!doc.is_structured()) return;
  struct Frame {
    const json* container;
    json::const_iterator next;
  };
  std::vector<Frame> frames{{&doc, doc.cbegin()}};
  while (!frames.empty()) {
    Frame& top = frames.back();
    if (top.next == top.container->cend()) {
      frames.pop_back();
      continue;
    }
    const json& child = *top.next++;
    if (!child.is_structured()) continue;
    if (frames.size() + 1 > static_cast<std::size_t>(limits::kMaxJsonDepth)) {
      std::string path;
      for (const Frame& f : frames) {
        const json::const_iterator at = std::prev(f.next);
        path += "/" + (f.container->is_object()
                           ? at.key()
                           : std::to_string(std::distance(f.container->cbegin(), at)));
      }
      throw core::InputError(file, path, tooDeep());
    }
    frames.push_back({&child, child.cbegin()});
  }
}

}  // namespace phongdiff::scene::detail
