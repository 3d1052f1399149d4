/*
 * hypot_shim: a hypot() made of correctly rounded IEEE operations only (|x|,
 * |y|, one division, one multiply-add written as two operations, sqrt), so it
 * gives the same bits on every platform. tests/test_aarch64.py preloads it
 * (LD_PRELOAD) into the x86_64 and the aarch64 runs of grasp-runner to show
 * that glibc's hypot, whose aarch64 build takes a fused multiply-add path, is
 * the one cause of the two runs' differences: with this shim they are
 * bit-identical. Build with -ffp-contract=off (no fused operations). Test
 * only: it is less accurate than glibc's (a few ulp).
 */
#include <math.h>

double hypot(double x, double y) {
    double a = fabs(x), b = fabs(y);
    if (isinf(a) || isinf(b)) return INFINITY;
    if (isnan(a) || isnan(b)) return a + b;
    if (a < b) {
        double t = a;
        a = b;
        b = t;
    }
    if (a == 0.0) return 0.0;
    double r = b / a;
    double s = r * r;
    return a * sqrt(1.0 + s);
}
