#include "phongdiff/perf/RowProcess.hpp"

#include <malloc.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "PeakMemory.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/perf/RawImageFile.hpp"

namespace phongdiff::perf {

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The parent blocks these for its cleanup thread (core::CleanupOnSignal); a row's
// process dies of them as any program would.
void defaultSignals() {
  sigset_t set;
  sigemptyset(&set);
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
    signal(s, SIG_DFL);
    sigaddset(&set, s);
  }
  sigprocmask(SIG_UNBLOCK, &set, nullptr);
}

json measure(const scene::Scene& s, const RowSpec& row, const RowContext& ctx) {
  if (row.renderer == "gl")
    setenv("LP_NUM_THREADS", std::to_string(row.options.threads).c_str(), 1);
  auto renderer = ctx.factory(row.renderer, row.backend, row.platform);
  const auto prepareStart = Clock::now();
  renderer->prepare(s, row.options);
  const double prepareMs = msSince(prepareStart);
  core::Image image;
  for (int i = 0; i < ctx.warmup; ++i) renderer->renderInto(image);
  std::vector<double> ms;
  const auto rowStart = Clock::now();
  while (static_cast<int>(ms.size()) < ctx.frames) {
    const auto start = Clock::now();
    renderer->renderInto(image);
    ms.push_back(msSince(start));
    if (ms.size() >= 3 && msSince(rowStart) > 1000.0 * ctx.rowSeconds) break;
  }
  // Read before the comparisons below, which are the bench's, not the renderer's.
  const std::uint64_t peak = peakResidentBytes();
  json provenance = json::object();
  for (const auto& [key, value] : renderer->provenance()) provenance[key] = value;
  json out = {{"description", renderer->description()},
              {"provenance", provenance},
              {"times", frameStats(ms).toJson()},
              {"prepare_ms", prepareMs},
              {"peak_rss_bytes", peak}};
  renderer.reset();
  if (row.isOracle()) writeRawImage(ctx.oracleImage, image);
  if (row.isLlvmpipe()) writeRawImage(ctx.llvmpipeImage, image);
  const auto against = [&image](const std::string& path) -> json {
    if (!std::filesystem::exists(path)) return nullptr;
    const core::Image reference = readRawImage(path);
    return errorFigures(compare::compare(image, reference, {.ssim = false}).metrics).toJson();
  };
  out["vs_oracle"] = row.isOracle() ? json() : against(ctx.oracleImage);
  out["vs_llvmpipe"] = row.isLlvmpipe() ? json() : against(ctx.llvmpipeImage);
  return out;
}

[[noreturn]] void childMain(const scene::Scene& s, const RowSpec& row, const RowContext& ctx,
                            int fd) {
  defaultSignals();
  std::string text;
  try {
    text = measure(s, row, ctx).dump();
  } catch (const std::exception& e) {
    text = json{{"error", e.what()}}.dump();
  } catch (...) {
    text = json{{"error", "unknown exception"}}.dump();
  }
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = write(fd, p, left);
    if (n <= 0) break;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  _exit(0);  // no destructors or atexit handlers of the parent's objects
}

std::string readAll(int fd) {
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace

RowResult runRowProcess(const scene::Scene& s, const RowSpec& row, const RowContext& ctx) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  malloc_trim(0);  // the child inherits the parent's resident pages: keep them few
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    close(fds[0]);
    childMain(s, row, ctx, fds[1]);
  }
  close(fds[1]);
  const std::string text = readAll(fds[0]);
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  RowResult r;
  if (WIFSIGNALED(status)) {
    r.error = "the row's process died of signal " + std::to_string(WTERMSIG(status));
    return r;
  }
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    r.error = "the row's process wrote no result";
    return r;
  }
  if (j.contains("error")) {
    r.error = j["error"].get<std::string>();
    return r;
  }
  r.description = j.at("description").get<std::string>();
  for (const auto& [key, value] : j.at("provenance").items())
    r.provenance.emplace_back(key, value.get<std::string>());
  r.times = FrameStats::fromJson(j.at("times"));
  r.prepareMs = j.at("prepare_ms").get<double>();
  r.peakRssBytes = j.at("peak_rss_bytes").get<std::uint64_t>();
  if (!j.at("vs_oracle").is_null()) r.vsOracle = ErrorFigures::fromJson(j["vs_oracle"]);
  if (!j.at("vs_llvmpipe").is_null()) r.vsLlvmpipe = ErrorFigures::fromJson(j["vs_llvmpipe"]);
  return r;
}

}  // namespace phongdiff::perf
