#pragma once
// Headless Chromium for the browser tests (Debian package `chromium`; FT_CHROMIUM names another
// binary): the flags that keep it off every network and profile, and a page driven through the
// DevTools protocol over a pipe (--remote-debugging-pipe: commands on the browser's fd 3,
// replies on its fd 4, each a JSON message ended by a NUL byte), so that a test can run script
// in the page, press keys and click as a user would, read the page's CPU time and take a
// screenshot.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/base64.h"
#include "core/json_io.h"

extern char** environ;

namespace ft::testing {

inline std::string ChromiumPath() {
  const char* env = std::getenv("FT_CHROMIUM");
  return env != nullptr && *env != '\0' ? env : "/usr/bin/chromium";
}

inline bool ChromiumAvailable() { return ::access(ChromiumPath().c_str(), X_OK) == 0; }

// Chromium with everything that could reach a network or a profile turned off.
inline std::vector<std::string> ChromiumFlags(const std::filesystem::path& profile) {
  return {"--headless",
          "--no-sandbox",
          "--disable-gpu",
          "--disable-quic",
          "--no-first-run",
          "--disable-background-networking",
          "--disable-component-update",
          "--disable-sync",
          "--hide-scrollbars",
          "--user-data-dir=" + profile.string()};
}

// One browser with one page, driven over the DevTools pipe. Every call waits at most
// `timeout_seconds` for its reply and throws std::runtime_error when none comes, when the page
// throws, or when the browser cannot be started; the destructor closes the browser (and kills
// it if it does not go).
class HeadlessPage {
 public:
  HeadlessPage(const std::filesystem::path& profile, int width, int height,
               const std::filesystem::path& log, double timeout_seconds = 60)
      : timeout_(timeout_seconds) {
    int to_browser[2], from_browser[2];
    if (::pipe2(to_browser, O_CLOEXEC) != 0 || ::pipe2(from_browser, O_CLOEXEC) != 0) {
      throw std::runtime_error("HeadlessPage: pipe() failed");
    }
    std::vector<std::string> args = {ChromiumPath()};
    for (const std::string& f : ChromiumFlags(profile)) args.push_back(f);
    args.push_back("--remote-debugging-pipe");
    args.push_back("--window-size=" + std::to_string(width) + "," + std::to_string(height));
    args.push_back("about:blank");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    posix_spawn_file_actions_adddup2(&actions, to_browser[0], 3);
    posix_spawn_file_actions_adddup2(&actions, from_browser[1], 4);
    const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(to_browser[0]);
    ::close(from_browser[1]);
    to_ = to_browser[1];
    from_ = from_browser[0];
    if (rc != 0) {
      pid_ = -1;
      throw std::runtime_error("HeadlessPage: cannot start " + args[0]);
    }
    // attach to the page the browser opened
    try {
      const Json targets = Call("Target.getTargets", Json::object(), false);
      std::string target;
      for (const Json& t : targets.at("targetInfos")) {
        if (t.at("type") == "page") target = t.at("targetId").get<std::string>();
      }
      if (target.empty()) throw std::runtime_error("HeadlessPage: the browser opened no page");
      session_ = Call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}}, false)
                     .at("sessionId")
                     .get<std::string>();
      Call("Performance.enable", Json::object());  // for MainThreadCpuSeconds
    } catch (...) {
      Close();
      throw;
    }
  }

  ~HeadlessPage() { Close(); }
  HeadlessPage(const HeadlessPage&) = delete;
  HeadlessPage& operator=(const HeadlessPage&) = delete;

  // Starts loading `url` (returns before the page has loaded: wait for it with WaitFor).
  void Open(const std::string& url) { Call("Page.navigate", {{"url", url}}); }

  // The value of `expression` in the page (a promise is awaited), as JSON.
  Json Evaluate(const std::string& expression) {
    const Json r =
        Call("Runtime.evaluate",
             {{"expression", expression}, {"awaitPromise", true}, {"returnByValue", true}});
    if (r.contains("exceptionDetails")) {
      throw std::runtime_error("the page threw: " + r.at("exceptionDetails").dump() + " in " +
                               expression);
    }
    const Json& v = r.at("result");
    return v.contains("value") ? v.at("value") : Json();
  }

  // Polls `condition` (a script expression; one that throws counts as false, as on a page still
  // loading) every 20 ms until it is true; false after `seconds`.
  bool WaitFor(const std::string& condition, double seconds = 20) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    const std::string test =
        "(function () { try { return !!(" + condition + "); } catch (e) { return false; } })()";
    while (std::chrono::steady_clock::now() < end) {
      if (Evaluate(test) == Json(true)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  // A left click at the centre of the first element matching `selector`, scrolled into view.
  void Click(const std::string& selector) {
    const Json at =
        Evaluate("(function () { var e = document.querySelector(" + Json(selector).dump() +
                 "); if (!e) throw new Error('no element ' + " + Json(selector).dump() +
                 "); e.scrollIntoView({block: 'center'}); var r = "
                 "e.getBoundingClientRect(); return [r.x + r.width / 2, r.y + "
                 "r.height / 2]; })()");
    for (const char* type : {"mousePressed", "mouseReleased"}) {
      Call("Input.dispatchMouseEvent", {{"type", type},
                                        {"x", at.at(0)},
                                        {"y", at.at(1)},
                                        {"button", "left"},
                                        {"clickCount", 1}});
    }
  }

  // A key pressed and released on the focused element: a DOM key name and its key code
  // ("ArrowRight", 39).
  void Press(const std::string& key, int key_code) {
    for (const char* type : {"rawKeyDown", "keyUp"}) {
      Call("Input.dispatchKeyEvent", {{"type", type},
                                      {"key", key},
                                      {"code", key},
                                      {"windowsVirtualKeyCode", key_code},
                                      {"nativeVirtualKeyCode", key_code}});
    }
  }

  // The CPU seconds the page's main thread has used so far (DevTools' Performance.getMetrics,
  // "ThreadTime"): the page's own work, which other processes on the machine do not stretch as
  // they stretch wall-clock time.
  double MainThreadCpuSeconds() {
    const Json metrics = Call("Performance.getMetrics", Json::object());
    for (const Json& m : metrics.at("metrics")) {
      if (m.at("name") == "ThreadTime") return m.at("value").get<double>();
    }
    throw std::runtime_error("HeadlessPage: the browser reports no ThreadTime");
  }

  // The window's content as PNG bytes.
  std::string Screenshot() {
    const Json r = Call("Page.captureScreenshot", {{"format", "png"}});
    return DecodeBase64(r.at("data").get<std::string>(), "Page.captureScreenshot");
  }

 private:
  // Asks the browser to close, waits up to 10 s for it to exit, else kills it.
  void Close() {
    if (pid_ > 0) {
      try {
        Call("Browser.close", Json::object(), false);
      } catch (const std::exception&) {
        // killed below
      }
      const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      int status = 0;
      while (::waitpid(pid_, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > end) {
          ::kill(pid_, SIGKILL);
          ::waitpid(pid_, &status, 0);
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
    pid_ = -1;
    if (to_ >= 0) ::close(to_);
    if (from_ >= 0) ::close(from_);
    to_ = from_ = -1;
  }

  // Sends one command (to the page's session, or to the browser) and returns its result.
  Json Call(const std::string& method, const Json& params, bool to_page = true) {
    const int id = next_id_++;
    Json message = {{"id", id}, {"method", method}, {"params", params}};
    if (to_page) message["sessionId"] = session_;
    std::string bytes = message.dump();
    bytes.push_back('\0');
    for (std::size_t done = 0; done < bytes.size();) {
      const ssize_t n = ::write(to_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) throw std::runtime_error("HeadlessPage: the browser is gone (" + method + ")");
      done += static_cast<std::size_t>(n);
    }
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_);
    for (;;) {
      // every complete message; events and other replies are skipped
      for (std::size_t nul; (nul = buffer_.find('\0')) != std::string::npos;) {
        const Json reply = Json::parse(buffer_.substr(0, nul));
        buffer_.erase(0, nul + 1);
        if (reply.value("id", -1) != id) continue;
        if (reply.contains("error")) {
          throw std::runtime_error(method + " failed: " + reply.at("error").dump());
        }
        return reply.at("result");
      }
      const int left = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                            end - std::chrono::steady_clock::now())
                                            .count());
      pollfd p{from_, POLLIN, 0};
      if (left <= 0 || ::poll(&p, 1, left) <= 0) {
        throw std::runtime_error("HeadlessPage: no reply to " + method);
      }
      char chunk[65536];
      const ssize_t n = ::read(from_, chunk, sizeof chunk);
      if (n <= 0) throw std::runtime_error("HeadlessPage: the browser is gone (" + method + ")");
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

  double timeout_;
  pid_t pid_ = -1;
  int to_ = -1;
  int from_ = -1;
  std::string session_;
  std::string buffer_;
  int next_id_ = 1;
};

}  // namespace ft::testing
