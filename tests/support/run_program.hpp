// Test helper: runs a command line through the shell and captures its exit status, standard
// output and standard error (for the CLI tests, which test the real programs).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace termes::testing {

struct ProgramRun {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// A fresh temporary directory for one test, removed by the caller if wanted.
inline std::string temporary_directory() {
  char pattern[] = "/tmp/termes-test-XXXXXX";
  const char* dir = mkdtemp(pattern);
  return dir ? dir : "/tmp";
}

inline ProgramRun run_program(const std::string& command_line) {
  static int counter = 0;
  const std::string base =
      "/tmp/termes-run-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
  const std::string full = command_line + " >" + base + ".out 2>" + base + ".err";
  const int raw = std::system(full.c_str());
  ProgramRun run;
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  run.out = slurp(base + ".out");
  run.err = slurp(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return run;
}

// The `termes` program of this build and the bundled examples (docs/examples/), for the CLI tests.
inline const std::string termes_cli = TERMES_BINARY_DIR "/apps/termes/termes";
inline const std::string examples = TERMES_SOURCE_DIR "/docs/examples/";

// Writes TEXT to the file PATH as it is (binary), replacing the file.
inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Runs the `termes` program of this build with these arguments (CLI tests; the test executables
// are compiled with TERMES_BINARY_DIR).
inline ProgramRun run_termes(const std::string& arguments) {
  return run_program(termes_cli + " " + arguments);
}

}  // namespace termes::testing
