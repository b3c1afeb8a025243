// Downstream use of emonav::sim through find_package(emonav).
#include <emonav/emonav.hpp>

int main() { return 0; }
