// SPDX-License-Identifier: Apache-2.0
// Named datasets (solver/archive.hpp) in an HDF5 file: each dataset a rows x components table
// of one native type, names with '/' as groups (`sph/x`). Object modification times are not
// recorded, so the same state gives the same bytes and two checkpoints compare with cmp.
// Every dataset carries the FNV-1a 64 of its bytes (core/checksum.hpp) in its attribute
// `fnv1a64`, and the file is in the HDF5 1.8 format, whose metadata is checksummed: a flipped
// byte, a truncated file or a dataset whose length was changed is refused on reading.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "solver/archive.hpp"

namespace shatter {

struct Hdf5FileImage;

// Writes `path` atomically: the datasets are assembled in memory and commit() writes the file
// image through writeFileAtomically (io/output_file.hpp). Without commit() nothing is written.
// Failures throw OutputError.
class Hdf5Writer final : public ArchiveWriter {
 public:
  explicit Hdf5Writer(std::string path);
  ~Hdf5Writer() override;
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  void write(const std::string& name, ScalarType type, std::size_t rows, std::size_t components,
             const void* data) override;
  void commit();

 private:
  std::string path_;
  std::unique_ptr<Hdf5FileImage> image_;  // the file's bytes, HDF5's core driver's memory
  long long file_ = -1;                   // hid_t
};

// Reads a checkpoint; a file that is missing, truncated, damaged or not HDF5, and a dataset
// that does not match its checksum, throw InputError naming the file and the dataset.
class Hdf5Reader final : public ArchiveReader {
 public:
  explicit Hdf5Reader(std::string path);
  ~Hdf5Reader() override;
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;

  std::size_t rows(const std::string& name, ScalarType type, std::size_t components) const override;
  void read(const std::string& name, ScalarType type, std::size_t components,
            void* data) const override;
  bool has(const std::string& name) const override;
  // Reads every dataset in the file and checks it against its checksum.
  void verifyAll() const;
  [[noreturn]] void refuse(const std::string& reason) const override;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  long long file_ = -1;  // hid_t
  std::uintmax_t fileBytes_ = 0;
};

}  // namespace shatter
