// Writes a small generated sequence with ground truth for the install test: make_test_sequence DIR [FRAMES]
#include <cstdlib>

#include "tests/support/synthetic_sequence.hpp"

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  canyon::test::write_street_sequence(argv[1], argc > 2 ? std::atoi(argv[2]) : 5);
  return 0;
}
