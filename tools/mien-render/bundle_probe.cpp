#include "bundle_probe.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "ofxImageEffect.h"

namespace mien::render {

namespace {

// Beyond these the child is stopped: listing plug-ins takes milliseconds.
constexpr auto kProbeTimeout = std::chrono::seconds(60);
constexpr size_t kMaxProbeOutput = size_t{4} << 20;
constexpr int kExitedInChild = 111;  // the binary called exit() while it was listed

// One line of text, whatever the binary put in it.
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return text;
}

bool printable_identifier(const char* text) {
  const size_t n = strnlen(text, 1025);
  if (n == 0 || n > 1024) return false;
  for (size_t i = 0; i < n; ++i)
    if (static_cast<unsigned char>(text[i]) < 0x20 || text[i] == 0x7f) return false;
  return true;
}

// The child's listing: lines "P\tMAJOR\tMINOR\tIDENTIFIER", "X\tPROBLEM" and "S" (declined
// by OfxSetHost); the caller adds "E" when it returns, so that a listing cut short shows.
std::string child_listing(const std::string& binary, const OfxHost* host) {
  std::ostringstream lines;
  void* library = dlopen(binary.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library) {
    const char* why = dlerror();
    lines << "X\tcannot open: " << one_line(why ? why : "unknown reason") << "\n";
    return lines.str();
  }
  const auto [count, get, set_host] = entry_points(library);
  if (!count || !get) {
    lines << "X\tnot an OFX plug-in (no OfxGetNumberOfPlugins/OfxGetPlugin)\n";
    return lines.str();
  }
  // OfxSetHost (1.4) comes first when present; kOfxStatFailed means "not for this host".
  if (set_host && set_host(host) == kOfxStatFailed) return "S\n";
  const int n = count();
  if (!plugin_count_taken(n)) {
    lines << "X\tOfxGetNumberOfPlugins says " << n << " plug-ins (this host takes 0 to "
          << kMaxPluginsPerBinary << ")\n";
    return lines.str();
  }
  for (int i = 0; i < n; ++i) {
    const OfxPlugin* plugin = get(i);
    if (!plugin || !plugin->pluginApi || !plugin->pluginIdentifier) continue;
    if (!printable_identifier(plugin->pluginIdentifier)) {
      lines << "X\tplug-in " << i << ": its identifier is not a line of printable text, skipped\n";
      continue;
    }
    if (!plugin_taken(plugin)) {
      lines << "X\t" << plugin->pluginIdentifier
            << ": not an image effect of API version 1, skipped\n";
      continue;
    }
    lines << "P\t" << plugin->pluginVersionMajor << "\t" << plugin->pluginVersionMinor << "\t"
          << plugin->pluginIdentifier << "\n";
  }
  return lines.str();
}

[[noreturn]] void list_in_child(const std::string& binary, const OfxHost* host, int out) {
  const int null = open("/dev/null", O_WRONLY);  // a plug-in printing as it loads stays quiet
  if (null >= 0) {
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
  }
  const std::string text = child_listing(binary, host) + "E\n";
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = write(out, text.data() + done, text.size() - done);
    if (n <= 0) break;
    done += static_cast<size_t>(n);
  }
  _exit(0);  // no atexit handlers, no leak report: the child only lists
}

std::string signal_name(int number) {
  const char* name = sigabbrev_np(number);
  return name ? "SIG" + std::string(name) : "signal " + std::to_string(number);
}

// Reads the child's lines until it closes the pipe, the timeout passes or the cap is hit.
// Returns false on the timeout (the child is then stopped).
bool read_listing(int in, std::string& text) {
  const auto deadline = std::chrono::steady_clock::now() + kProbeTimeout;
  char buffer[65536];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd ready{in, POLLIN, 0};
    const int polled = poll(&ready, 1, static_cast<int>(left.count()));
    if (polled < 0 && errno == EINTR) continue;
    if (polled <= 0) return false;  // the time is up, or the pipe cannot be polled: stop it
    const ssize_t n = read(in, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    if (text.size() < kMaxProbeOutput) text.append(buffer, static_cast<size_t>(n));
  }
}

struct RunningProbe {
  pid_t child = -1;  // -1: the child could not start (the problem is recorded)
  int listing = -1;  // the pipe's reading end
};

RunningProbe start_probe(const std::string& binary, const OfxHost* host, BinaryProbe& probe) {
  auto problem = [&](const std::string& what) { probe.problems.push_back(binary + ": " + what); };
  int pipe_ends[2];
  if (pipe2(pipe_ends, O_CLOEXEC) != 0) {
    problem(std::string("cannot list its plug-ins: ") + std::strerror(errno));
    return {};
  }
  const pid_t child = fork();
  if (child < 0) {
    close(pipe_ends[0]);
    close(pipe_ends[1]);
    problem(std::string("cannot list its plug-ins: ") + std::strerror(errno));
    return {};
  }
  if (child == 0) {
    // A binary that calls exit() as it loads must not run the parent's exit handlers here:
    // they wait for threads this copy of the process does not have (log4cplus's, through
    // OpenImageIO). The newest handler runs first and ends the child at once.
    std::atexit([] { _exit(kExitedInChild); });
    // A crash is the kernel's to report, as a signal: a sanitizer's handler (the ASan build's)
    // would turn it into exit status 1.
    for (const int crash : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) signal(crash, SIG_DFL);
    close(pipe_ends[0]);
    list_in_child(binary, host, pipe_ends[1]);
  }
  close(pipe_ends[1]);
  return {child, pipe_ends[0]};
}

void finish_probe(const std::string& binary, RunningProbe running, BinaryProbe& probe) {
  auto problem = [&](const std::string& what) { probe.problems.push_back(binary + ": " + what); };
  if (running.child < 0) return;
  std::string text;
  const bool finished = read_listing(running.listing, text);
  close(running.listing);
  if (!finished) kill(running.child, SIGKILL);
  int status = 0;
  while (waitpid(running.child, &status, 0) < 0 && errno == EINTR) {
  }
  if (!finished) {
    problem("did not finish listing its plug-ins within " + std::to_string(kProbeTimeout.count()) +
            " s");
    return;
  }
  if (WIFSIGNALED(status)) {
    problem("crashed (" + signal_name(WTERMSIG(status)) +
            ") while it was opened or listed its plug-ins");
    return;
  }
  std::istringstream lines(text);
  std::string line;
  bool complete = false, declined = false;
  std::vector<ProbedPlugin> plugins;
  while (std::getline(lines, line)) {
    if (line == "E")
      complete = true;
    else if (line == "S")
      declined = true;
    else if (line.rfind("X\t", 0) == 0)
      problem(line.substr(2));
    else if (line.rfind("P\t", 0) == 0) {
      std::istringstream fields(line.substr(2));
      ProbedPlugin plugin;
      fields >> plugin.major >> plugin.minor;
      fields.ignore(1);
      std::getline(fields, plugin.identifier);
      if (!plugin.identifier.empty()) plugins.push_back(std::move(plugin));
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExitedInChild) {
    problem("ended the process (it called exit()) while it was opened or listed its plug-ins");
    return;
  }
  if (!complete || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    problem("ended the process (status " +
            std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
            ") while it was opened or listed its plug-ins");
    return;
  }
  probe.usable = !declined && !plugins.empty();
  probe.plugins = std::move(plugins);
}

}  // namespace

bool plugin_count_taken(int count) { return count >= 0 && count <= kMaxPluginsPerBinary; }

bool plugin_taken(const OfxPlugin* plugin) {
  return plugin && plugin->pluginApi && plugin->pluginIdentifier &&
         std::strcmp(plugin->pluginApi, kOfxImageEffectPluginApi) == 0 && plugin->apiVersion == 1;
}

EntryPoints entry_points(void* library) {
  EntryPoints entry;
  entry.count = reinterpret_cast<decltype(entry.count)>(dlsym(library, "OfxGetNumberOfPlugins"));
  entry.get = reinterpret_cast<decltype(entry.get)>(dlsym(library, "OfxGetPlugin"));
  entry.set_host = reinterpret_cast<decltype(entry.set_host)>(dlsym(library, "OfxSetHost"));
  return entry;
}

std::vector<BinaryProbe> probe_binaries(const std::vector<std::string>& binaries,
                                        const OfxHost* host) {
  // A few children at once: opening a large binary (relocating its libraries) is most of
  // the time, and the cores share it.
  constexpr size_t kAtOnce = 8;
  std::vector<BinaryProbe> probes(binaries.size());
  for (size_t first = 0; first < binaries.size(); first += kAtOnce) {
    const size_t last = std::min(binaries.size(), first + kAtOnce);
    std::vector<RunningProbe> running;
    for (size_t i = first; i < last; ++i)
      running.push_back(start_probe(binaries[i], host, probes[i]));
    for (size_t i = first; i < last; ++i) finish_probe(binaries[i], running[i - first], probes[i]);
  }
  return probes;
}

}  // namespace mien::render
