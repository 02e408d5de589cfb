// make_report_store OUT.db [--hostile]: writes the hand-made store of report_store.hpp, for
// tests/report_browser_test.sh (which cannot call C++ itself). OUT.db must not exist.
#include <cstdio>
#include <exception>
#include <string>

#include "tests/report_store.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3 || (argc == 3 && std::string(argv[2]) != "--hostile")) {
    std::fprintf(stderr, "usage: %s OUT.db [--hostile]\n", argv[0]);
    return 2;
  }
  try {
    offrisk::testing::write_report_store(argv[1], OFFRISK_SOURCE_DIR, argc == 3);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_report_store: %s\n", e.what());
    return 1;
  }
  return 0;
}
