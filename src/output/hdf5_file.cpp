#include "output/hdf5_file.hpp"

#include "core/error.hpp"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <cstdio>
#include <filesystem>

namespace mps {

namespace {

/// Closes an HDF5 handle when it goes out of scope.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

/// Selects rows [start[0], start[0] + size[0]) of the file space (all columns), or nothing on
/// both spaces when the rank has no rows: every rank must still take part in collective I/O.
void selectRows(hid_t file_space, hid_t memory_space, const hsize_t start[2], const hsize_t size[2]) {
  if (size[0] > 0) {
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, size, nullptr);
  } else {
    H5Sselect_none(file_space);
    H5Sselect_none(memory_space);
  }
}

/// Free bytes on the file system of the folder of `path` (-1 if it cannot be told).
double freeBytes(const std::string &path) {
  std::string folder = std::filesystem::path(path).parent_path().string();
  if (folder.empty()) folder = ".";
  struct statvfs fs {};
  if (statvfs(folder.c_str(), &fs) != 0) return -1.0;
  return static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
}

/// Rank 0's part of reserve(): "" or why the bytes cannot be had.
std::string reserveBytes(const std::string &path, std::uint64_t bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY);
  if (fd < 0) return std::strerror(errno);
  // mode 0 extends the file; HDF5 truncates it to its real end when it closes
  int error = ::fallocate(fd, 0, 0, static_cast<off_t>(bytes)) == 0 ? 0 : errno;
  ::close(fd);
  if (error == EOPNOTSUPP || error == ENOSYS) // no reservation on this file system: compare with the free space
    error = freeBytes(path) >= 0 && freeBytes(path) < static_cast<double>(bytes) ? ENOSPC : 0;
  return error == 0 ? "" : std::strerror(error);
}

/// "; 0.1 MB free on its file system" for the folder of `path` (empty if it cannot be told).
std::string freeSpaceNote(const std::string &path) {
  const double free = freeBytes(path);
  if (free < 0) return "";
  char note[80];
  std::snprintf(note, sizeof note, " (%.2f MB free on its file system)", free / 1e6);
  return note;
}

} // namespace

Hdf5File::Hdf5File(const std::string &path, Mode mode, const Communicator &comm) : m_path(path), m_comm(comm) {
  H5Eset_auto(H5E_DEFAULT, nullptr, nullptr); // failures are reported by fail(), once, in one line
  Handle access{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  H5Pset_fapl_mpio(access.id, comm.raw(), MPI_INFO_NULL);
  m_file = mode == Mode::Create ? H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.id)
                                : H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.id);
  if (m_comm.any(m_file < 0)) {
    if (m_file >= 0) H5Fclose(m_file);
    m_file = -1;
    throw Error("cannot " + std::string(mode == Mode::Create ? "create" : "open") + " HDF5 file '" + path + "'");
  }
  m_collective = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(m_collective, H5FD_MPIO_COLLECTIVE);
}

Hdf5File::~Hdf5File() {
  if (m_collective >= 0) H5Pclose(m_collective);
  if (m_file >= 0) H5Fclose(m_file);
}

void Hdf5File::close() {
  if (m_file < 0) return;
  const herr_t flushed = H5Fflush(m_file, H5F_SCOPE_LOCAL);
  const herr_t closed = H5Fclose(m_file);
  m_file = -1;
  checkWrite(flushed < 0 || closed < 0 ? -1 : 0, "cannot complete the file");
}

void Hdf5File::fail(const std::string &what) const { throw Error("HDF5 file '" + m_path + "': " + what); }

void Hdf5File::reserve(std::uint64_t bytes) {
  std::string problem;
  if (m_comm.isRoot()) problem = reserveBytes(m_path, bytes);
  if (!m_comm.any(!problem.empty())) return;
  H5Fclose(m_file); // nothing written yet: the ranks agree
  m_file = -1;
  if (m_comm.isRoot()) std::remove(m_path.c_str());
  const std::string note = freeSpaceNote(m_path);
  char need[64];
  std::snprintf(need, sizeof need, "%.2f MB", static_cast<double>(bytes) / 1e6);
  fail("cannot reserve the " + std::string(need) + " it needs: " + problem + note);
}

void Hdf5File::checkWrite(herr_t status, const std::string &what) const {
  if (!m_comm.any(status < 0)) return;
  const std::string message = "HDF5 file '" + m_path + "': " + what + freeSpaceNote(m_path) + "; the file is removed";
  if (m_comm.isRoot()) std::remove(m_path.c_str());
  abortTogether(message, m_comm.isRoot());
}

bool Hdf5File::exists(const std::string &name) const {
  // every link on the path must exist for H5Lexists not to fail
  std::size_t slash = 0;
  while ((slash = name.find('/', slash + 1)) != std::string::npos)
    if (H5Lexists(m_file, name.substr(0, slash).c_str(), H5P_DEFAULT) <= 0) return false;
  return H5Lexists(m_file, name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::string> Hdf5File::members(const std::string &group) const {
  std::vector<std::string> names;
  if (!exists(group)) return names;
  Handle g{H5Gopen2(m_file, group.c_str(), H5P_DEFAULT), H5Gclose};
  H5G_info_t info{};
  if (g.id < 0 || H5Gget_info(g.id, &info) < 0) fail("cannot read group " + group);
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t length = H5Lget_name_by_idx(g.id, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    if (length < 0) fail("cannot read group " + group);
    std::string name(static_cast<std::size_t>(length) + 1, '\0');
    H5Lget_name_by_idx(g.id, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(length));
    names.push_back(name);
  }
  return names;
}

void Hdf5File::createGroup(const std::string &name) {
  if (exists(name)) return;
  Handle links{H5Pcreate(H5P_LINK_CREATE), H5Pclose};
  H5Pset_create_intermediate_group(links.id, 1);
  Handle group{H5Gcreate2(m_file, name.c_str(), links.id, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  if (group.id < 0) fail("cannot create group " + name);
}

void Hdf5File::writeRowsRaw(const std::string &name, hid_t type, const void *data, std::size_t local_rows,
                            int columns) {
  const std::int64_t rows = static_cast<std::int64_t>(local_rows);
  const hsize_t total = static_cast<hsize_t>(m_comm.sum(rows));
  const hsize_t first = static_cast<hsize_t>(m_comm.exclusiveScan(rows));
  const int rank = columns > 1 ? 2 : 1;
  const hsize_t file_dims[2] = {total, static_cast<hsize_t>(columns)};
  Handle file_space{H5Screate_simple(rank, file_dims, nullptr), H5Sclose};
  Handle dataset{H5Dcreate2(m_file, name.c_str(), type, file_space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  checkWrite(dataset.id < 0 ? -1 : 0, "cannot create dataset " + name);
  const hsize_t start[2] = {first, 0}, count[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(columns)};
  Handle memory_space{H5Screate_simple(rank, count, nullptr), H5Sclose};
  selectRows(file_space.id, memory_space.id, start, count);
  checkWrite(H5Dwrite(dataset.id, type, memory_space.id, file_space.id, m_collective, data), "cannot write dataset " + name);
}

std::int64_t Hdf5File::rowCount(const std::string &name) const {
  if (!exists(name)) return 0;
  Handle dataset{H5Dopen2(m_file, name.c_str(), H5P_DEFAULT), H5Dclose};
  Handle space{H5Dget_space(dataset.id), H5Sclose};
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.id, dims, nullptr);
  return static_cast<std::int64_t>(dims[0]);
}

void Hdf5File::readRowsRaw(const std::string &name, hid_t type, std::int64_t first, std::size_t count, int columns,
                           void *out) const {
  Handle dataset{H5Dopen2(m_file, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (dataset.id < 0) fail("no dataset " + name);
  Handle file_space{H5Dget_space(dataset.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(file_space.id);
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(file_space.id, dims, nullptr);
  if ((rank == 1 ? 1 : static_cast<int>(dims[1])) != columns) fail("dataset " + name + " has the wrong column count");
  if (m_comm.any(static_cast<hsize_t>(first) + count > dims[0])) // rank counts that do not add up
    fail("dataset " + name + " has fewer rows than asked for");
  const hsize_t start[2] = {static_cast<hsize_t>(first), 0}, size[2] = {count, static_cast<hsize_t>(columns)};
  Handle memory_space{H5Screate_simple(rank, size, nullptr), H5Sclose};
  selectRows(file_space.id, memory_space.id, start, size);
  if (m_comm.any(H5Dread(dataset.id, type, memory_space.id, file_space.id, m_collective, out) < 0))
    fail("cannot read dataset " + name);
}

void Hdf5File::writeSmallRaw(const std::string &name, hid_t type, const void *data, std::size_t count) {
  const hsize_t dims[1] = {count};
  Handle file_space{H5Screate_simple(1, dims, nullptr), H5Sclose};
  Handle dataset{H5Dcreate2(m_file, name.c_str(), type, file_space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  checkWrite(dataset.id < 0 ? -1 : 0, "cannot create dataset " + name);
  if (!m_comm.isRoot()) H5Sselect_none(file_space.id);
  Handle memory_space{H5Screate_simple(1, dims, nullptr), H5Sclose};
  if (!m_comm.isRoot()) H5Sselect_none(memory_space.id);
  checkWrite(H5Dwrite(dataset.id, type, memory_space.id, file_space.id, m_collective, data), "cannot write dataset " + name);
}

void Hdf5File::writeSmall(const std::string &name, const std::vector<double> &values) {
  writeSmallRaw(name, H5T_NATIVE_DOUBLE, values.data(), values.size());
}
void Hdf5File::writeSmallIntegers(const std::string &name, const std::vector<std::int64_t> &values) {
  writeSmallRaw(name, H5T_NATIVE_INT64, values.data(), values.size());
}

void Hdf5File::readSmallRaw(const std::string &name, hid_t type, void *out, std::size_t &count, bool sizing) const {
  Handle dataset{H5Dopen2(m_file, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (dataset.id < 0) fail("no dataset " + name);
  Handle space{H5Dget_space(dataset.id), H5Sclose};
  hsize_t dims[1] = {0};
  H5Sget_simple_extent_dims(space.id, dims, nullptr);
  count = dims[0];
  if (sizing) return;
  if (H5Dread(dataset.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0) fail("cannot read dataset " + name);
}

std::vector<double> Hdf5File::readSmallReal(const std::string &name) const {
  std::size_t count = 0;
  readSmallRaw(name, H5T_NATIVE_DOUBLE, nullptr, count, true);
  std::vector<double> values(count);
  readSmallRaw(name, H5T_NATIVE_DOUBLE, values.data(), count, false);
  return values;
}

std::vector<std::int64_t> Hdf5File::readSmallInteger(const std::string &name) const {
  std::size_t count = 0;
  readSmallRaw(name, H5T_NATIVE_INT64, nullptr, count, true);
  std::vector<std::int64_t> values(count);
  readSmallRaw(name, H5T_NATIVE_INT64, values.data(), count, false);
  return values;
}

} // namespace mps
