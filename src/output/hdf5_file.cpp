#include "output/hdf5_file.hpp"

#include "core/error.hpp"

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

} // namespace

Hdf5File::Hdf5File(const std::string &path, Mode mode, const Communicator &comm) : m_path(path), m_comm(comm) {
  H5Eset_auto(H5E_DEFAULT, nullptr, nullptr); // failures are reported by fail(), once, in one line
  Handle access{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  H5Pset_fapl_mpio(access.id, comm.raw(), MPI_INFO_NULL);
  m_file = mode == Mode::Create ? H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.id)
                                : H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.id);
  if (m_file < 0) throw Error("cannot " + std::string(mode == Mode::Create ? "create" : "open") + " HDF5 file '" +
                              path + "'");
  m_collective = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(m_collective, H5FD_MPIO_COLLECTIVE);
}

Hdf5File::~Hdf5File() {
  if (m_collective >= 0) H5Pclose(m_collective);
  if (m_file >= 0) H5Fclose(m_file);
}

void Hdf5File::fail(const std::string &what) const { throw Error("HDF5 file '" + m_path + "': " + what); }

bool Hdf5File::exists(const std::string &name) const {
  // every link on the path must exist for H5Lexists not to fail
  std::size_t slash = 0;
  while ((slash = name.find('/', slash + 1)) != std::string::npos)
    if (H5Lexists(m_file, name.substr(0, slash).c_str(), H5P_DEFAULT) <= 0) return false;
  return H5Lexists(m_file, name.c_str(), H5P_DEFAULT) > 0;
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
  if (dataset.id < 0) fail("cannot create dataset " + name);
  const hsize_t start[2] = {first, 0}, count[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(columns)};
  Handle memory_space{H5Screate_simple(rank, count, nullptr), H5Sclose};
  selectRows(file_space.id, memory_space.id, start, count);
  if (H5Dwrite(dataset.id, type, memory_space.id, file_space.id, m_collective, data) < 0)
    fail("cannot write dataset " + name);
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
  if (static_cast<hsize_t>(first) + count > dims[0]) fail("dataset " + name + " has fewer rows than asked for");
  const hsize_t start[2] = {static_cast<hsize_t>(first), 0}, size[2] = {count, static_cast<hsize_t>(columns)};
  Handle memory_space{H5Screate_simple(rank, size, nullptr), H5Sclose};
  selectRows(file_space.id, memory_space.id, start, size);
  if (H5Dread(dataset.id, type, memory_space.id, file_space.id, m_collective, out) < 0)
    fail("cannot read dataset " + name);
}

void Hdf5File::writeSmallRaw(const std::string &name, hid_t type, const void *data, std::size_t count) {
  const hsize_t dims[1] = {count};
  Handle file_space{H5Screate_simple(1, dims, nullptr), H5Sclose};
  Handle dataset{H5Dcreate2(m_file, name.c_str(), type, file_space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  if (dataset.id < 0) fail("cannot create dataset " + name);
  if (!m_comm.isRoot()) H5Sselect_none(file_space.id);
  Handle memory_space{H5Screate_simple(1, dims, nullptr), H5Sclose};
  if (!m_comm.isRoot()) H5Sselect_none(memory_space.id);
  if (H5Dwrite(dataset.id, type, memory_space.id, file_space.id, m_collective, data) < 0)
    fail("cannot write dataset " + name);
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
