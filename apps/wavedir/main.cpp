#include <iostream>

#include "wavedir/core/version.hpp"

int main() {
  std::cout << wavedir::version_line() << "\n";
  return 0;
}
