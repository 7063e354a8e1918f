#pragma once
// Hdf5File: one HDF5 file opened by all ranks of a communicator through MPI-IO, with
// collective row-block I/O. A "row dataset" is (rows, columns) with rows spread over the
// ranks: each rank writes (or reads) its own contiguous hyperslab of rows, placed by an
// exclusive scan of the ranks' row counts, so no data passes through rank 0.
//
// Every call is collective: all ranks call it in the same order with the same names. Any
// HDF5 failure throws mps::Error naming the file and the object on every rank.
//
// A full disk: a writer first reserve()s the bytes the file will take (fallocate: the file
// system either gives them or refuses at once), so a full disk is an mps::Error before any
// data is written, and the partial file is removed. A write that fails all the same (the
// reservation too small, a file system that cannot reserve) is seen on every rank (each
// write's status is reduced), but HDF5 cannot close such a file collectively (its ranks'
// metadata caches disagree and the close hangs): the file is removed and every rank aborts
// after one line "mpslosh: error: ..." (abortTogether).
//
// close() flushes and closes the file and throws if that fails (a file whose last metadata
// never reached the disk is not complete); the destructor closes quietly (after an error).
#include "core/communicator.hpp"

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace mps {

class Hdf5File {
public:
  enum class Mode { Create, Read };

  Hdf5File(const std::string &path, Mode mode, const Communicator &comm);
  ~Hdf5File();
  Hdf5File(const Hdf5File &) = delete;
  Hdf5File &operator=(const Hdf5File &) = delete;

  const std::string &path() const { return m_path; }
  /// Flushes and closes the file (collective); throws mps::Error if anything fails to reach it.
  void close();
  /// Reserves `bytes` for the file on its file system (collective, right after Create); throws
  /// mps::Error, closing and removing the file, if the file system has not that much room.
  void reserve(std::uint64_t bytes);

  /// Creates a group (and its parents) if missing.
  void createGroup(const std::string &name);
  /// Writes this rank's `local_rows` rows of `columns` values at the rank's offset.
  template <class T>
  void writeRows(const std::string &name, const T *data, std::size_t local_rows, int columns = 1) {
    writeRowsRaw(name, nativeType<T>(), data, local_rows, columns);
  }
  /// Reads rows [first, first + count) of a row dataset into out (resized).
  template <class T> void readRows(const std::string &name, std::int64_t first, std::size_t count, std::vector<T> &out,
                                   int columns = 1) {
    out.resize(count * columns);
    readRowsRaw(name, nativeType<T>(), first, count, columns, out.data());
  }
  /// Rows of a row dataset (0 if it is missing).
  std::int64_t rowCount(const std::string &name) const;
  bool exists(const std::string &name) const;
  /// Names of the members of a group, in name order (empty if the group is missing).
  std::vector<std::string> members(const std::string &group) const;

  /// A small dataset written by rank 0 (same values expected on every rank).
  void writeSmall(const std::string &name, const std::vector<double> &values);
  void writeSmallIntegers(const std::string &name, const std::vector<std::int64_t> &values);
  std::vector<double> readSmallReal(const std::string &name) const;
  std::vector<std::int64_t> readSmallInteger(const std::string &name) const;

private:
  template <class T> static hid_t nativeType();
  void writeRowsRaw(const std::string &name, hid_t type, const void *data, std::size_t local_rows, int columns);
  void readRowsRaw(const std::string &name, hid_t type, std::int64_t first, std::size_t count, int columns,
                   void *out) const;
  void writeSmallRaw(const std::string &name, hid_t type, const void *data, std::size_t count);
  void readSmallRaw(const std::string &name, hid_t type, void *out, std::size_t &count, bool sizing) const;
  [[noreturn]] void fail(const std::string &what) const;
  /// Throws on every rank if `status` is negative on any (after a collective write).
  void checkWrite(herr_t status, const std::string &what) const;

  std::string m_path;
  Communicator m_comm;
  hid_t m_file = -1;
  hid_t m_collective = -1; ///< dataset transfer property list: collective MPI-IO
};

template <> inline hid_t Hdf5File::nativeType<double>() { return H5T_NATIVE_DOUBLE; }
template <> inline hid_t Hdf5File::nativeType<float>() { return H5T_NATIVE_FLOAT; }
template <> inline hid_t Hdf5File::nativeType<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> inline hid_t Hdf5File::nativeType<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> inline hid_t Hdf5File::nativeType<std::uint8_t>() { return H5T_NATIVE_UINT8; }

} // namespace mps
