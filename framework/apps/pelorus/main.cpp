#include <cstdio>
int main() { std::puts("pelorus (bootstrapping)"); return 0; }
