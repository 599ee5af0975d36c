#include "athletics/hash.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "athletics/errors.hpp"

namespace athletics {
namespace {

namespace fs = std::filesystem;

// FIPS 180-2, appendix B (SHA-256 examples).
TEST(Sha256, FipsVectorAbc) {
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, EmptyString) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, FipsVector448Bits) {
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, FipsVectorMillionA) {
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Feeding the same bytes in odd-sized pieces crosses every block-boundary case.
TEST(Sha256, StreamingMatchesOneShot) {
  std::string message;
  for (int i = 0; i < 1000; ++i) message += char('a' + i % 26);
  Sha256 sha;
  for (std::size_t at = 0, piece = 1; at < message.size(); at += piece, piece = piece % 67 + 1) {
    sha.update(std::string_view(message).substr(at, piece));
  }
  EXPECT_EQ(sha.hexDigest(), sha256Hex(message));
}

class HashFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("athletics_hash_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(root_ / "assets");
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string write(const std::string& relative, const std::string& bytes) {
    const fs::path path = root_ / relative;
    std::ofstream(path, std::ios::binary) << bytes;
    return path.string();
  }
  fs::path root_;
};

TEST_F(HashFileTest, FileHashIsHashOfItsBytes) {
  const std::string bytes("a\0b\r\nc", 6);
  EXPECT_EQ(sha256FileHex(write("assets/x.bin", bytes)), sha256Hex(bytes));
}

TEST_F(HashFileTest, MissingFileIsInputError) {
  EXPECT_THROW(sha256FileHex((root_ / "nope").string()), InputError);
  Hasher hasher(root_.string());
  EXPECT_THROW(hasher.addFile((root_ / "nope").string()), InputError);
}

TEST_F(HashFileTest, FileLabelIsRelativeToProjectRoot) {
  const std::string path = write("assets/prop.yaml", "size: 1\n");
  Hasher hasher(root_.string());
  hasher.addFile(path);
  ASSERT_EQ(hasher.parts().size(), 1u);
  EXPECT_EQ(hasher.parts()[0].first, "file:assets/prop.yaml");
  EXPECT_EQ(hasher.parts()[0].second, sha256Hex("size: 1\n"));
}

// The same tree at another place gives the same digest: no absolute path leaks into it.
TEST_F(HashFileTest, DigestDoesNotDependOnWhereTheRootIs) {
  const std::string path = write("assets/prop.yaml", "size: 1\n");
  const fs::path copy = root_.string() + "_copy";
  fs::create_directories(copy / "assets");
  fs::copy_file(path, copy / "assets/prop.yaml");
  Hasher here(root_.string()), there(copy.string());
  here.add("shot", "x").addFile(path);
  there.add("shot", "x").addFile((copy / "assets/prop.yaml").string());
  EXPECT_EQ(here.hexDigest(), there.hexDigest());
  fs::remove_all(copy);
}

TEST(Hasher, DigestIsHashOfManifest) {
  Hasher hasher;
  hasher.add("format", "sim 1").add("shot", "name stand\n");
  EXPECT_EQ(hasher.manifest(), "format\t" + sha256Hex("sim 1") + "\nshot\t" + sha256Hex("name stand\n") + "\n");
  EXPECT_EQ(hasher.hexDigest(), sha256Hex(hasher.manifest()));
}

TEST(Hasher, LabelsOrderAndContentAllCount) {
  const auto digest = [](const std::string& l1, const std::string& c1, const std::string& l2,
                         const std::string& c2) {
    Hasher hasher;
    hasher.add(l1, c1).add(l2, c2);
    return hasher.hexDigest();
  };
  const std::string base = digest("a", "1", "b", "2");
  EXPECT_EQ(base, digest("a", "1", "b", "2"));
  EXPECT_NE(base, digest("b", "2", "a", "1"));
  EXPECT_NE(base, digest("a", "1", "c", "2"));
  EXPECT_NE(base, digest("a", "1", "b", "3"));
  // Moving bytes between a label and its content is not a collision.
  EXPECT_NE(digest("a", "12", "b", "2"), digest("a1", "2", "b", "2"));
}

TEST(Hasher, LabelWithNewlineIsRejected) {
  Hasher hasher;
  EXPECT_THROW(hasher.add("a\nb", "x"), std::invalid_argument);
}

}  // namespace
}  // namespace athletics
