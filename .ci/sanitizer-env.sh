# shellcheck shell=bash
# Run-time options of the sanitizer builds (docs/sanitizers.md). Sourced by .ci/sanitize; to run
# the ASan/UBSan tests by hand:  . .ci/sanitizer-env.sh && ctest --test-dir build-asan
# Every variable already set is kept, so that a run can be tuned from outside.
spacearm_ci_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# Leaks are errors; the initialisation-order checks cost little.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:check_initialization_order=1:strict_init_order=1}
# Leaks of Mesa's OSMesa/llvmpipe only (the file says which and why); nothing of ours. No tally at
# exit: it would land on stderr, which the --quiet tests require to be empty. use_tls=0: no
# thread-local storage taken as roots, as LeakSanitizer reads a bogus dynamic-TLS block of the
# dlopen'ed libOSMesa/libLLVM in some processes and crashes (docs/sanitizers.md); without those
# roots a leak can only be reported that is not one, never missed.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$spacearm_ci_dir/lsan.supp:print_suppressions=0:use_tls=0}
# Every UB is fatal (the builds also compile with -fno-sanitize-recover=undefined), with a stack.
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Symbolised stacks (llvm-14, .ci/packages/ci); addr2line otherwise.
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && [ -x /usr/bin/llvm-symbolizer-14 ]; then
  export ASAN_SYMBOLIZER_PATH=/usr/bin/llvm-symbolizer-14
fi
unset spacearm_ci_dir
