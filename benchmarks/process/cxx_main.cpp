// The floor of any program that loads libstdc++ and prints through it, as `sgfpt --version` does
// (issue 19): one version line through std::cout.
#include <iostream>

int main() {
  std::cout << "cxx_main 0.1.0" << std::endl;
  return 0;
}
