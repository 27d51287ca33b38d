// `tauwalk view DIR`: a small read-only web server for one run's output folder and the viewer page.
#include <fmt/core.h>
#include <pthread.h>

#include <array>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <thread>
#include <vector>

#include "commands.h"
#include "diagnostics.h"
#include "exit_codes.h"
#include "file_bytes.h"
#include "served_files.h"
// Last: through <resolv.h> it defines `_res` as a macro, a name Eigen's headers (above, by way of
// commands.h) use for a parameter.
#include <httplib.h>

namespace tauwalk::cli {
namespace {

namespace fs = std::filesystem;

// The files of a run the viewer reads; without them there is nothing to play.
constexpr std::array<const char*, 3> kRunFilesNeeded = {"scene.glb", "trace.json", "scene.json"};
// The viewer's own files (its page, script and style in public/) and three.js as npm installed it
// (viewer/package-lock.json).
constexpr const char* kViewerPublic = "public";
constexpr const char* kViewerPage = "index.html";
constexpr const char* kThree = "node_modules/three";
constexpr const char* kThreeModule = "node_modules/three/build/three.module.js";

// Where the viewer's files are: given, or next to an installed binary, or the source tree's.
fs::path FindViewerDir(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* env = std::getenv("TAUWALK_VIEWER_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return TAUWALK_VIEWER_DIR;
}

// One line on stderr per refused request, whole (the server's threads may log at once).
void LogRefused(const httplib::Request& request, const char* why) {
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  fmt::print(stderr, "view: refused {} {} from {}: {}\n", request.method, request.target,
             request.remote_addr, why);
  std::fflush(stderr);
}

// Answers every request: GET and HEAD of a file under one of `roots`, 404 for anything else.
httplib::Server::HandlerResponse Answer(const httplib::Request& request,
                                        httplib::Response& response,
                                        const std::vector<ServedRoot>& roots) {
  // Read-only: nothing but reading is allowed, whatever the path.
  if (request.method != "GET" && request.method != "HEAD") {
    LogRefused(request, "read-only");
    response.status = 405;
    response.set_header("Allow", "GET, HEAD");
    response.set_content("405 method not allowed\n", "text/plain");
    return httplib::Server::HandlerResponse::Handled;
  }
  const std::string path =
      request.path == "/" ? std::string("/viewer/") + kViewerPage : request.path;
  const std::optional<fs::path> file = ResolveServedPath(path, roots);
  std::optional<std::string> bytes;
  if (file) bytes = ReadFileBytes(*file);
  if (!bytes) {
    LogRefused(request, file ? "unreadable" : "not a file of this run or of the viewer");
    response.status = 404;
    response.set_content("404 not found\n", "text/plain");
    return httplib::Server::HandlerResponse::Handled;
  }
  response.status = 200;
  // The run may be written again while it is viewed: never cache.
  response.set_header("Cache-Control", "no-store");
  response.set_header("X-Content-Type-Options", "nosniff");
  response.set_content(std::move(*bytes), ContentTypeFor(*file).c_str());
  return httplib::Server::HandlerResponse::Handled;
}

}  // namespace

int ViewCommand(const ViewOptions& options) {
  std::error_code ec;
  const fs::path run_dir = fs::canonical(options.dir, ec);
  if (ec || !fs::is_directory(run_dir)) {
    PrintError(fmt::format("{}: not a folder (the output folder of `tauwalk run`)", options.dir));
    return kExitBadInput;
  }
  for (const char* name : kRunFilesNeeded) {
    if (!fs::is_regular_file(run_dir / name, ec)) {
      PrintError(fmt::format(
          "{}: no {} (written by `tauwalk run`, not with --no-animation or --animate none)",
          options.dir, name));
      return kExitBadInput;
    }
  }
  const fs::path viewer_given = FindViewerDir(options.viewer_dir);
  const fs::path viewer_dir = fs::canonical(viewer_given, ec);
  if (ec || !fs::is_regular_file(viewer_dir / kViewerPublic / kViewerPage) ||
      !fs::is_regular_file(viewer_dir / kThreeModule)) {
    PrintError(fmt::format("{}: no viewer there ({} and {}; scripts/setup.sh installs three.js)",
                           viewer_given.string(), std::string(kViewerPublic) + "/" + kViewerPage,
                           kThreeModule));
    return kExitFailure;
  }
  const std::vector<ServedRoot> roots = {
      {"/run/", run_dir},
      {"/viewer/", fs::canonical(viewer_dir / kViewerPublic, ec)},
      {"/three/", fs::canonical(viewer_dir / kThree, ec)},
  };

  // SIGINT and SIGTERM stop the server cleanly: they are blocked here, before the server's threads
  // start (which inherit the mask), and taken by one thread that waits for them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  httplib::Server server;
  server.set_pre_routing_handler(
      [&roots](const httplib::Request& request, httplib::Response& response) {
        return Answer(request, response, roots);
      });
  const int port = options.port == 0
                       ? server.bind_to_any_port(options.host)
                       : (server.bind_to_port(options.host, options.port) ? options.port : -1);
  if (port < 0) {
    PrintError(fmt::format("cannot listen on {}:{} (in use, or not an address of this machine)",
                           options.host, options.port));
    return kExitFailure;
  }

  std::thread stopper([&server, &stop_signals] {
    int signal = 0;
    sigwait(&stop_signals, &signal);
    server.stop();
  });
  const std::string host =
      options.host.find(':') != std::string::npos ? "[" + options.host + "]" : options.host;
  fmt::print("tauwalk view: {} at http://{}:{}/ (Ctrl-C to stop)\n", run_dir.string(), host, port);
  std::fflush(stdout);
  const bool served = server.listen_after_bind();
  // The stopper waits for a signal; when the server ended on its own, send it one.
  if (!served) pthread_kill(stopper.native_handle(), SIGTERM);
  stopper.join();
  if (!served) {
    PrintError(fmt::format("the server on {}:{} stopped", options.host, port));
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace tauwalk::cli
