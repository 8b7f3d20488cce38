// SHA-256 against the FIPS 180-4 / NIST example vectors.
#include "base/Sha256.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "base/InputFile.h"

namespace spacearm::base {
namespace {

TEST(Sha256, NistVectors) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// A file hashed in pieces gives the hash of its whole content (the NIST million 'a's, and
// sizes around the 256 KiB piece), and a file over the cap is refused.
TEST(Sha256, AFileHashedInPiecesIsItsContentsHash) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("spacearm-sha-" + std::to_string(::getpid()));
  for (std::size_t n :
       {std::size_t{0}, std::size_t{1000000}, std::size_t{262144}, std::size_t{262145}}) {
    std::string bytes(n, 'a');
    for (std::size_t i = 0; i < n; i += 977) bytes[i] = static_cast<char>(i % 251);
    std::ofstream(p, std::ios::binary) << bytes;
    std::uint64_t size = 0;
    EXPECT_EQ(sha256OfFile(p, 1 << 20, &size), sha256Hex(bytes)) << n;
    EXPECT_EQ(size, n);
  }
  EXPECT_THROW(sha256OfFile(p, 1000), InputFileError);
  std::filesystem::remove(p);
}

}  // namespace
}  // namespace spacearm::base
