// Base64 against RFC 4648's test vectors, and float32 arrays against their bytes by hand.
#include <gtest/gtest.h>

#include <string>

#include "base/Base64.h"

using spacearm::base::base64;
using spacearm::base::base64Floats;

TEST(Base64, Rfc4648Vectors) {
  const std::pair<std::string, std::string> cases[] = {{"", ""},
                                                       {"f", "Zg=="},
                                                       {"fo", "Zm8="},
                                                       {"foo", "Zm9v"},
                                                       {"foob", "Zm9vYg=="},
                                                       {"fooba", "Zm9vYmE="},
                                                       {"foobar", "Zm9vYmFy"}};
  for (const auto& [in, out] : cases) EXPECT_EQ(base64(in.data(), in.size()), out) << in;
}

TEST(Base64, FloatsAreLittleEndianFloat32) {
  // 1.0f is 0x3f800000: bytes 00 00 80 3f; -2.0f is 0xc0000000: bytes 00 00 00 c0.
  EXPECT_EQ(base64Floats({1.0f}), "AACAPw==");
  EXPECT_EQ(base64Floats({1.0f, -2.0f}), "AACAPwAAAMA=");
  EXPECT_EQ(base64Floats({}), "");
}
