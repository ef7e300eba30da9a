// STREAM-like triad a[i] = b[i] + s c[i] (McCalpin's STREAM benchmark, the "triad"
// kernel): sustained memory bandwidth of this machine for 1..T OpenMP threads. Arrays of
// 2^25 doubles (256 MiB each, far beyond the caches); best of 10 repetitions; 24 bytes
// moved per element (two loads, one store; write-allocate traffic not counted, as in
// STREAM).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
    const std::size_t n = std::size_t(1) << 25;
    const int maxThreads = argc > 1 ? std::atoi(argv[1]) : omp_get_max_threads();
    std::vector<double> a(n), b(n), c(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        a[i] = 0.0;
        b[i] = 1.0;
        c[i] = 2.0;
    }
    for (int t = 1; t <= maxThreads; ++t) {
        omp_set_num_threads(t);
        double best = 1e30;
        for (int rep = 0; rep < 10; ++rep) {
            const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 3.0 * c[i];
            const double s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            best = std::min(best, s);
        }
        std::printf("%d %.3f\n", t, 24.0 * double(n) / best / 1e9);
    }
    return a[n / 2] == 7.0 ? 0 : 1; // keeps the loop from being optimised away
}
