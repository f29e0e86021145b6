#include <cstdio>

int main() {
    std::puts("shadelab");
    return 0;
}
