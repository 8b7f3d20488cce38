// Preloaded into spacearm by the output tests: SIGKILLs the process just before its N-th
// rename (SPACEARM_KILL_AT_RENAME=N) or just after it (SPACEARM_KILL_AFTER_RENAME=N), so that a
// test can stop a commit at each of its steps.
#include <dlfcn.h>

#include <csignal>
#include <cstdlib>

namespace {

int calls = 0;

void maybeDie() {
  const char* at = std::getenv("SPACEARM_KILL_AT_RENAME");
  if (at && ++calls == std::atoi(at)) std::raise(SIGKILL);
}

int diedAfter(int result) {
  static int done = 0;
  const char* after = std::getenv("SPACEARM_KILL_AFTER_RENAME");
  if (after && ++done == std::atoi(after)) std::raise(SIGKILL);
  return result;
}

template <typename F>
F real(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" {

int rename(const char* a, const char* b) {
  maybeDie();
  return diedAfter(real<int (*)(const char*, const char*)>("rename")(a, b));
}

int renameat(int fa, const char* a, int fb, const char* b) {
  maybeDie();
  return diedAfter(real<int (*)(int, const char*, int, const char*)>("renameat")(fa, a, fb, b));
}

int renameat2(int fa, const char* a, int fb, const char* b, unsigned flags) {
  maybeDie();
  return diedAfter(real<int (*)(int, const char*, int, const char*, unsigned)>("renameat2")(
      fa, a, fb, b, flags));
}
}
