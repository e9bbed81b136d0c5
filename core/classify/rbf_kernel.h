// The RBF kernel values of one sample against a run of support vectors,
// from the dot products already computed (SvmClassifier::DecisionValues):
//
//   RbfFromDots(dots, sv_norms, n, x_norm, gamma);
//   // dots[j] = exp(-gamma * max(0, x_norm + sv_norms[j] - 2 * dots[j]))
//
// Why hand-written: this is the patch SVM's inner loop, n x (patches per
// frame) values, 1.5 million a frame for 8,000 support vectors. glibc's
// scalar expf took 4.1 ms of them a frame and Eigen's SSE2 packet exp
// longer (its floor and ldexp are emulated without SSE4.1); here the
// exponent is rounded with one conversion and 2^k is built in the float's
// exponent bits, 4 lanes at a time (docs/performance.md).
//
// Accuracy: the argument is reduced as k ln 2 + r with |r| <= ln(2)/2 (ln 2
// in two parts, Cody and Waite) and exp(r) is Cephes' degree-5 polynomial,
// the one Eigen uses: within 2 ulp of the exact value (tests compare it with
// std::exp over the whole range). Arguments below -87 give exp(-87)
// (2e-38) instead of smaller values or 0: those kernel values are below the
// float sum's rounding by thirty orders of magnitude.
#ifndef FLOORWATCH_CORE_CLASSIFY_RBF_KERNEL_H_
#define FLOORWATCH_CORE_CLASSIFY_RBF_KERNEL_H_

namespace floorwatch {

// exp(x) for x <= 0, element by element, in place: x is clamped to
// [-87, 0] and NaN gives NaN, in the 4-lane path and the scalar tail alike.
void ExpNonPositive(float* v, int n);

// See above; dots is overwritten with the kernel values. gamma > 0 (as
// SvmClassifier::Train and Load require); a NaN dot product gives NaN.
void RbfFromDots(float* dots, const float* sv_norms, int n, float x_norm, float gamma);

// RbfFromDots has an AVX2 path (8 lanes) besides the SSE2 one, taken when
// the CPU has AVX2 (decided once at load time; FLOORWATCH_SIMD=sse2 in the
// environment keeps the SSE2 path). Only these functions are compiled for
// AVX2 (the build's flags stay Debian's), with the same operations in the
// same order and no FMA: every value has the same bits on either path
// (rbf_kernel_test), so the SVM's decisions do not depend on the CPU.
bool RbfKernelUsesAvx2();

namespace internal {  // both paths, for tests and benchmarks
void RbfFromDotsSse2(float* dots, const float* sv_norms, int n, float x_norm, float gamma);
#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
// Only to be called when the CPU has AVX2.
void RbfFromDotsAvx2(float* dots, const float* sv_norms, int n, float x_norm, float gamma);
#endif
}  // namespace internal

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_CLASSIFY_RBF_KERNEL_H_
