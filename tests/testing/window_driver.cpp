#include "window_driver.h"

#include <cstdlib>
#include <filesystem>
#include <random>

#include "io/read_file.h"

namespace holo::testing {

// Xvfb runs with -noreset: by default it resets when its last client leaves
// (the editor killed with kill -9, no xdotool connected), and an editor
// started during the reset found no display (seen under a parallel ctest).
std::string xvfb_run() {
  std::random_device rd;
  return "xvfb-run -a -n " + std::to_string(100 + rd() % 9000) + " ";
}

bool have_window_tools() {
  return std::system("command -v xvfb-run >/dev/null 2>&1") == 0 &&
         std::system("command -v xdotool >/dev/null 2>&1") == 0;
}

// What every driver starts with: the binary, the test's directory, and
// helpers to wait for a title (an extended regex), press keys with the
// pointer over the window (no window manager: keys go to the window under
// the pointer), and collect the editor's exit status.
std::string window_prelude(const TempDir& tmp) {
  const char* asan = std::getenv("ASAN_OPTIONS");
  // As in test_gui: Mesa's GLX driver leaks what no suppression can name.
  const std::string asan_env =
      asan ? "export ASAN_OPTIONS='" + std::string(asan) + ":detect_leaks=0'\n" : "";
  return "set -u\n" + asan_env + "export XDG_STATE_HOME='" + tmp.path("state") +
         "'\n"
         "BIN='" +
         HOLORECON_BINARY + "'\nD='" + tmp.path("") +
         "'\n"
         "cd \"$D\"\n"
         "app=\n"
         "start() { \"$BIN\" \"$@\" --size 1280x800 2>>\"$D/app.log\" & app=$!; }\n"
         "title() {\n"
         "  i=0\n"
         "  until xdotool search --name \"$1\" >/dev/null 2>&1; do\n"
         "    i=$((i+1))\n"
         "    if [ $i -gt 600 ]; then\n"
         "      echo \"no window titled /$1/ within 30 s; titles:\" >&2\n"
         "      xdotool search --name . getwindowname %@ >&2\n"
         "      kill -9 $app; exit 3\n"
         "    fi\n"
         "    sleep 0.05\n"
         "  done\n"
         "}\n"
         // await CONDITION: a shell condition, true within 30 s, or the driver stops.
         "await() {\n"
         "  i=0\n"
         "  until sh -c \"$1\"; do\n"
         "    i=$((i+1))\n"
         "    if [ $i -gt 300 ]; then echo \"not true within 30 s: $1\" >&2; kill -9 $app; exit 3; "
         "fi\n"
         "    sleep 0.1\n"
         "  done\n"
         "}\n"
         "keys() { xdotool mousemove 640 400; sleep 0.2; xdotool key --delay 60 \"$@\"; sleep 0.2; "
         "}\n"
         "finish() { wait $app; echo $? > \"$D/exit.txt\"; }\n";
}

Driven drive(const TempDir& tmp, const std::string& body) {
  const std::string driver = tmp.write("drive.sh", window_prelude(tmp) + body);
  const std::string cmd = xvfb_run() + "-s '-screen 0 2560x1440x24 -noreset' sh " + driver + " 2>" +
                          tmp.path("driver.err");
  Driven d;
  d.rc = std::system(cmd.c_str());
  if (std::filesystem::exists(tmp.path("app.log"))) d.log = read_file_bytes(tmp.path("app.log"));
  if (std::filesystem::exists(tmp.path("exit.txt")))
    d.exit_status = std::stoi(read_file_bytes(tmp.path("exit.txt")));
  if (std::filesystem::exists(tmp.path("driver.err")))
    d.log += read_file_bytes(tmp.path("driver.err"));
  return d;
}

}  // namespace holo::testing
