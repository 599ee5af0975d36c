// Content hashes for "same inputs → nothing to do": SHA-256 (FIPS 180-4) of strings and
// files, and a Hasher that combines labelled parts into one digest a stage records in its
// output. No dependency: the algorithm is small and must give the same bytes everywhere.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace athletics {

// Streaming SHA-256: update() any number of times, then digest() once.
class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t size);
  void update(std::string_view data) { update(data.data(), data.size()); }
  std::array<std::uint8_t, 32> digest();  // finalises; the object is spent afterwards
  std::string hexDigest();                // 64 lowercase hex digits

 private:
  void compress(const std::uint8_t* block);
  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t totalBytes_ = 0;
};

std::string sha256Hex(std::string_view data);
// The file's bytes. Throws InputError (file, no line) if it cannot be read.
std::string sha256FileHex(const std::string& path);

// The hash of a stage's inputs: an ordered list of labelled parts. The digest is the SHA-256
// of one line per part, "LABEL\tSHA256(CONTENT)\n", so it depends on the labels, their order and
// every part's content, and parts() tells a stage (or an animator) which part changed.
//   Hasher h(projectRoot);
//   h.add("format", "sim 1").add("shot", simInputsCanonical(shot)).addFile(modelYaml);
//   cache.inputHash = h.hexDigest();
class Hasher {
 public:
  // `projectRoot` makes file labels relative ("file:assets/models/woman/model.yaml"), so the
  // digest does not depend on where the checkout lives.
  explicit Hasher(std::string projectRoot = "");

  Hasher& add(std::string_view label, std::string_view content);
  // Label "file:PATH" with PATH relative to the project root (absolute if outside it),
  // content the SHA-256 of the file's bytes. Throws InputError if the file cannot be read.
  Hasher& addFile(const std::string& path);

  // (label, SHA-256 hex of the part's content), in the order added.
  const std::vector<std::pair<std::string, std::string>>& parts() const { return parts_; }
  std::string manifest() const;   // the text that is hashed: one "LABEL\tDIGEST" line per part
  std::string hexDigest() const;

 private:
  std::string projectRoot_;
  std::vector<std::pair<std::string, std::string>> parts_;
};

}  // namespace athletics
