#include "accelcal/report/pdf.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace accelcal::report {

namespace {

namespace fs = std::filesystem;

std::optional<std::string> on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string dirs(path);
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const auto colon = dirs.find(':', start);
    const std::string dir = dirs.substr(start, colon - start);
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return std::nullopt;
}

bool is_pdf(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  char head[5] = {};
  in.read(head, 5);
  return in.gcount() == 5 && std::string(head, 5) == "%PDF-";
}

// SIGTERM and SIGINT are held while the browser prints (where the caller has not blocked them
// itself): one that comes stops the print, whose files are removed, before it ends the program.
class HeldStopSignals {
 public:
  HeldStopSignals() {
    sigemptyset(&stop_);
    sigaddset(&stop_, SIGTERM);
    sigaddset(&stop_, SIGINT);
    ::pthread_sigmask(SIG_BLOCK, &stop_, &old_);
    held_ = !sigismember(&old_, SIGTERM) && !sigismember(&old_, SIGINT);
  }
  ~HeldStopSignals() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  HeldStopSignals(const HeldStopSignals&) = delete;
  HeldStopSignals& operator=(const HeldStopSignals&) = delete;

  /// The mask the browser runs with: the caller's.
  const sigset_t& caller_mask() const { return old_; }
  /// Waits up to `ms` for a stop signal; 0 when none came (or they were the caller's to take).
  int wait(int ms) const {
    if (!held_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(ms));
      return 0;
    }
    const timespec t{0, ms * 1000000L};
    const int sig = ::sigtimedwait(&stop_, nullptr, &t);
    return sig > 0 ? sig : 0;
  }
  /// Restores the caller's mask and delivers `sig` as it would have been.
  void deliver(int sig) {
    ::pthread_sigmask(SIG_SETMASK, &old_, nullptr);
    ::raise(sig);
  }

 private:
  sigset_t stop_{}, old_{};
  bool held_ = false;
};

// Waits for `pid` up to `timeout_s`; kills it (its process group) when it takes longer or a stop
// signal comes. Returns its exit status, or -1 when it was killed or did not exit normally;
// `stopped_by` is the signal that stopped it, if one did.
int wait_for(pid_t pid, double timeout_s, const HeldStopSignals& signals, int& stopped_by) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (true) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (r < 0) return -1;
    stopped_by = signals.wait(50);
    if (stopped_by != 0 || std::chrono::steady_clock::now() > deadline) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
  }
}

}  // namespace

std::optional<std::string> find_chromium(const PdfOptions& options) {
  if (!options.chromium.empty()) {
    if (::access(options.chromium.c_str(), X_OK) == 0) return options.chromium;
    return on_path(options.chromium);
  }
  if (const char* env = std::getenv("ACCELCAL_CHROMIUM"); env != nullptr && *env != '\0') {
    return find_chromium(PdfOptions{env, options.timeout_s});
  }
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    if (auto found = on_path(name)) return found;
  }
  return std::nullopt;
}

PdfResult print_pdf(const std::string& html_file, const std::string& pdf_file,
                    const PdfOptions& options) {
  PdfResult result;
  HeldStopSignals signals;
  const auto browser = find_chromium(options);
  if (!browser) {
    result.reason =
        "Chromium was not found (install Debian's chromium, or name the browser in "
        "ACCELCAL_CHROMIUM)";
    return result;
  }
  result.chromium_found = true;
  std::error_code ec;
  // A profile of its own, so that two prints at once (two stations) do not share one.
  std::string profile_template = (fs::temp_directory_path() / "accelcal-chromium-XXXXXX").string();
  if (::mkdtemp(profile_template.data()) == nullptr) {
    result.reason =
        "cannot make a temporary browser profile in " + fs::temp_directory_path().string();
    return result;
  }
  const std::string profile = profile_template;
  // Printed beside the file and renamed over it once whole: a failed print leaves no part.
  const std::string out = fs::absolute(pdf_file).string() + ".part";
  fs::remove(out, ec);
  // The page is accelcal's own file and nothing is fetched: Chromium's sandbox, which needs
  // user namespaces a container or root may not have, adds nothing here.
  std::vector<std::string> args = {*browser,
                                   "--headless",
                                   "--no-sandbox",
                                   "--disable-gpu",
                                   "--no-first-run",
                                   "--disable-extensions",
                                   "--user-data-dir=" + profile,
                                   "--no-pdf-header-footer",
                                   "--print-to-pdf=" + out,
                                   "file://" + fs::absolute(html_file).string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Killed with its children; the browser takes signals as the caller would.
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setsigmask(&attr, &signals.caller_mask());
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, browser->c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  int status = -1;
  int stopped_by = 0;
  if (spawned == 0) status = wait_for(pid, options.timeout_s, signals, stopped_by);
  fs::remove_all(profile, ec);
  if (stopped_by != 0) {
    fs::remove(out, ec);
    signals.deliver(stopped_by);  // ends the program, as the signal would have
    result.reason = "stopped by signal " + std::to_string(stopped_by);
    return result;
  }
  if (spawned != 0) {
    result.reason = "cannot start " + *browser;
  } else if (status != 0) {
    result.reason = status < 0 ? *browser + " did not finish within " +
                                     std::to_string(static_cast<int>(options.timeout_s)) + " s"
                               : *browser + " exited with status " + std::to_string(status);
  } else if (!is_pdf(out)) {
    result.reason = *browser + " wrote no PDF to " + pdf_file;
  } else {
    fs::rename(out, pdf_file, ec);
    if (ec) result.reason = "cannot write " + pdf_file + ": " + ec.message();
    result.written = !ec;
  }
  fs::remove(out, ec);
  return result;
}

}  // namespace accelcal::report
