// cmake/CpuArch.cmake: compiled with SPSPH_CPU_ARCH's flags and run, to see whether code for that CPU
// runs on the build machine. The probe is built without optimisation, so it may not itself use the
// target's instructions: it asks the CPU for each instruction set the flags enabled instead (exit 2
// if one is missing; an illegal instruction ends it with a signal).
#include <cstdio>

int main() {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  __builtin_cpu_init();
  const char* missing = nullptr;
#if defined(__AVX512F__)
  if (!__builtin_cpu_supports("avx512f")) missing = "avx512f";
#endif
#if defined(__AVX2__)
  if (!__builtin_cpu_supports("avx2")) missing = "avx2";
#endif
#if defined(__FMA__)
  if (!__builtin_cpu_supports("fma")) missing = "fma";
#endif
#if defined(__AVX__)
  if (!__builtin_cpu_supports("avx")) missing = "avx";
#endif
#if defined(__BMI2__)
  if (!__builtin_cpu_supports("bmi2")) missing = "bmi2";
#endif
  if (missing) {
    std::printf("this CPU lacks %s\n", missing);
    return 2;
  }
#endif
  std::printf("ok\n");
  return 0;
}
