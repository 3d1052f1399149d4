/*
 * libm_probe: the C runtime's transcendental functions on a fixed set of
 * arguments, printed as IEEE bit patterns, one line per function. Built like
 * pair_host (gcc for Linux, x86_64-w64-mingw32-gcc for Windows/wine, the
 * aarch64 cross gcc for qemu), it shows which of the functions the FMUs'
 * binaries import (sin, cos, sincos, tan, atan, atan2, acos, exp, log, pow,
 * hypot, fmod) give different last bits on two platforms: the cause the tests
 * name for the FMU outputs' differences.
 */
#define _GNU_SOURCE
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

void sincos(double x, double *s, double *c); /* GNU, also in mingw-w64's libmingwex */

#define N 20000

static uint64_t bits(double x) {
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return b;
}

/* SplitMix64: the same arguments on every platform */
static uint64_t state = 0x2545f4914f6cdd1dULL;
static double uniform(double lo, double hi) {
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return lo + (hi - lo) * ((double)(z >> 11) * 0x1.0p-53);
}

/* a checksum per function: FNV-1a over the result bits, and the results
 * themselves for the caller to compare one by one */
static void line(FILE *out, const char *name, const double *r, int n) {
    fprintf(out, "%s", name);
    for (int i = 0; i < n; i++) fprintf(out, " %016llx", (unsigned long long)bits(r[i]));
    fputc('\n', out);
}

int main(int argc, char **argv) {
    static double x[N], y[N], r[N], r2[N];
    FILE *out = argc > 1 ? fopen(argv[1], "wb") : stdout;
    if (!out) return 1;
    for (int i = 0; i < N; i++) {
        x[i] = uniform(-3.5, 3.5); /* joint angles, task-frame angles */
        y[i] = uniform(-3.5, 3.5);
    }
    for (int i = 0; i < N; i++) r[i] = sin(x[i]);
    line(out, "sin", r, N);
    for (int i = 0; i < N; i++) r[i] = cos(x[i]);
    line(out, "cos", r, N);
    for (int i = 0; i < N; i++) sincos(x[i], &r[i], &r2[i]);
    line(out, "sincos.sin", r, N);
    line(out, "sincos.cos", r2, N);
    for (int i = 0; i < N; i++) r[i] = tan(0.4 * x[i]);
    line(out, "tan", r, N);
    for (int i = 0; i < N; i++) r[i] = atan(3.0 * x[i]);
    line(out, "atan", r, N);
    for (int i = 0; i < N; i++) r[i] = atan2(y[i], x[i]);
    line(out, "atan2", r, N);
    for (int i = 0; i < N; i++) r[i] = acos(x[i] / 3.5);
    line(out, "acos", r, N);
    for (int i = 0; i < N; i++) r[i] = exp(x[i]);
    line(out, "exp", r, N);
    for (int i = 0; i < N; i++) r[i] = log(fabs(x[i]) + 1e-3);
    line(out, "log", r, N);
    for (int i = 0; i < N; i++) r[i] = pow(fabs(x[i]) + 1e-3, y[i]);
    line(out, "pow", r, N);
    for (int i = 0; i < N; i++) r[i] = hypot(x[i], y[i]);
    line(out, "hypot", r, N);
    for (int i = 0; i < N; i++) r[i] = fmod(7.0 * x[i], y[i]);
    line(out, "fmod", r, N);
    return fclose(out) == 0 ? 0 : 1;
}
