// The `freerun` command (placeholder until the app lands).
#include <cstdio>
int main() {
    std::puts("freerun 0.1.0");
    return 0;
}
