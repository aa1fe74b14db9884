#include "ExternalTimer.hpp"

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/perf/RawImageFile.hpp"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace phongdiff::perf {

namespace {

std::string termsWord(const scene::Terms& t) {
  const std::pair<bool, const char*> terms[] = {
      {t.ambient, "ambient"}, {t.diffuse, "diffuse"}, {t.specular, "specular"}};
  std::string s;
  for (const auto& term : terms)
    if (term.first) {
      if (!s.empty()) s += ',';
      s += term.second;
    }
  return s;
}

}  // namespace

RowResult runExternalTimer(const std::string& program, const std::string& sceneFile, int width,
                           int height, const RowSpec& row, const RowContext& ctx) {
  std::vector<std::string> args = {
      program,         sceneFile,
      "--shader",      shadingWord(row.options.shading),
      "--terms",       termsWord(row.options.terms),
      "--size",        std::to_string(width) + "x" + std::to_string(height),
      "--backend",     row.backend,
      "--frames",      std::to_string(ctx.frames),
      "--warmup",      std::to_string(ctx.warmup),
      "--max-seconds", std::to_string(ctx.rowSeconds),
      "--image",       ctx.timerImage};
  if (!ctx.timerPlatform.empty()) args.insert(args.end(), {"--platform", ctx.timerPlatform});
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    close(fds[0]);
    dup2(fds[1], STDOUT_FILENO);
    setenv("LP_NUM_THREADS", std::to_string(row.options.threads).c_str(), 1);
    sigset_t all;
    sigfillset(&all);
    sigprocmask(SIG_UNBLOCK, &all, nullptr);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  close(fds[1]);
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  RowResult r;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    r.error = program;
    r.error += WIFEXITED(status) ? " failed: exit " : " failed: signal ";
    r.error += std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status));
    return r;
  }
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.contains("frames_ms")) {
    r.error = program;
    r.error += " printed no frame times";
    return r;
  }
  r.description = j.value("renderer", "");
  r.times = frameStats(j.at("frames_ms").get<std::vector<double>>());
  r.prepareMs = j.value("prepare_ms", 0.0);
  r.peakRssBytes = static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;
  // Its last frame against the references, here in the parent (the timer's memory is
  // already measured): no triangle ids, so no same-triangle figure.
  const auto against = [&ctx](const std::string& path) -> std::optional<ErrorFigures> {
    if (!std::filesystem::exists(path) || !std::filesystem::exists(ctx.timerImage))
      return std::nullopt;
    return errorFigures(
        compare::compare(readRawImage(ctx.timerImage), readRawImage(path), {.ssim = false})
            .metrics);
  };
  r.vsOracle = against(ctx.oracleImage);
  r.vsLlvmpipe = against(ctx.llvmpipeImage);
  std::error_code ignored;
  std::filesystem::remove(ctx.timerImage, ignored);
  return r;
}

}  // namespace phongdiff::perf
