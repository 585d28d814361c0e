#include "io/Hotm_Checkpoint.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <regex>
#include <unordered_map>

#include "core/Hotm_Error.hpp"

namespace hotm {

namespace fs = std::filesystem;

namespace {

const int kFormat = 1;  // bumped when the layout changes; a restart refuses another format

// Closes an HDF5 handle on scope exit.
struct H5 {
  hid_t id;
  herr_t (*close)(hid_t);
  H5(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  ~H5() {
    if (id >= 0) close(id);
  }
  H5(const H5&) = delete;
  H5& operator=(const H5&) = delete;
};

// Every rank learns whether any failed; all throw the first failing rank's message.
void agree(MPI_Comm comm, const std::string& err, ExitCode code) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int mine = err.empty() ? size : rank;
  int first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return;
  std::string msg = err;
  int n = static_cast<int>(msg.size());
  MPI_Bcast(&n, 1, MPI_INT, first, comm);
  msg.resize(static_cast<std::size_t>(n));
  MPI_Bcast(&msg[0], n, MPI_CHAR, first, comm);
  throw Error(code, msg);
}

void attrLong(hid_t obj, const char* name, long long v) {
  H5 sp(H5Screate(H5S_SCALAR), H5Sclose);
  H5 a(H5Acreate2(obj, name, H5T_NATIVE_LLONG, sp.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  H5Awrite(a.id, H5T_NATIVE_LLONG, &v);
}
void attrDouble(hid_t obj, const char* name, double v) {
  H5 sp(H5Screate(H5S_SCALAR), H5Sclose);
  H5 a(H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, sp.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  H5Awrite(a.id, H5T_NATIVE_DOUBLE, &v);
}
long long readAttrLong(hid_t obj, const char* name) {
  long long v = 0;
  H5 a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (a.id < 0 || H5Aread(a.id, H5T_NATIVE_LLONG, &v) < 0) throw std::runtime_error(std::string("attribute ") + name);
  return v;
}
double readAttrDouble(hid_t obj, const char* name) {
  double v = 0;
  H5 a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (a.id < 0 || H5Aread(a.id, H5T_NATIVE_DOUBLE, &v) < 0) throw std::runtime_error(std::string("attribute ") + name);
  return v;
}

// Collective: a dataset of total x comps values, this rank's n rows at offset.
bool writeRows(hid_t group, const std::string& name, hid_t type, const void* data, long long n, long long offset,
               long long total, int comps) {
  hsize_t dims[2] = {static_cast<hsize_t>(total), static_cast<hsize_t>(comps)};
  H5 fspace(H5Screate_simple(2, dims, nullptr), H5Sclose);
  H5 dset(H5Dcreate2(group, name.c_str(), type, fspace.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (dset.id < 0) return false;
  if (total == 0) return true;  // an empty value (no heat fluxes, no writer state): the dataset alone
  hsize_t start[2] = {static_cast<hsize_t>(offset), 0}, count[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(comps)};
  H5 mspace(H5Screate_simple(2, count, nullptr), H5Sclose);
  if (n > 0) {
    H5Sselect_hyperslab(fspace.id, H5S_SELECT_SET, start, nullptr, count, nullptr);
  } else {
    H5Sselect_none(fspace.id);
    H5Sselect_none(mspace.id);
  }
  H5 dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  H5Pset_dxpl_mpio(dxpl.id, H5FD_MPIO_COLLECTIVE);
  return H5Dwrite(dset.id, type, mspace.id, fspace.id, dxpl.id, n > 0 ? data : nullptr) >= 0;
}

// Collective writes of a small global value (every rank passes the same data; all of it is written by rank 0).
bool writeGlobal(hid_t group, const std::string& name, hid_t type, const void* data, long long n, int rank) {
  const long long total = n;
  return writeRows(group, name, type, data, rank == 0 ? n : 0, 0, total, 1);
}

// Reads a whole dataset (independent read) as `type`; returns the row count, cols via `comps`.
template <class T>
bool readAll(hid_t group, const std::string& name, hid_t type, std::vector<T>& out, long long& rows, int& comps) {
  if (H5Lexists(group, name.c_str(), H5P_DEFAULT) <= 0) return false;
  H5 d(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (d.id < 0) return false;
  H5 sp(H5Dget_space(d.id), H5Sclose);
  hsize_t dims[2] = {0, 1};
  const int nd = H5Sget_simple_extent_ndims(sp.id);
  H5Sget_simple_extent_dims(sp.id, dims, nullptr);
  rows = static_cast<long long>(dims[0]);
  comps = nd == 2 ? static_cast<int>(dims[1]) : 1;
  out.resize(static_cast<std::size_t>(rows) * static_cast<std::size_t>(comps));
  if (out.empty()) return true;
  return H5Dread(d.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0;
}

std::string checkpointName(long long step) { return "checkpoint_" + std::to_string(step) + ".h5"; }

std::vector<std::pair<long long, fs::path>> listCheckpoints(const std::string& dir) {
  std::vector<std::pair<long long, fs::path>> v;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return v;
  static const std::regex re("checkpoint_([0-9]+)\\.h5");
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string n = e.path().filename().string();
    if (std::regex_match(n, m, re)) v.emplace_back(std::stoll(m[1]), e.path());
  }
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

void RestartState::check(const std::string& name) const {
  for (const Entry& e : entries_)
    if (e.name == name) throw Error(ExitCode::Internal, "restart state '" + name + "' registered twice");
}
void RestartState::addDouble(const std::string& name, double* v) {
  check(name);
  entries_.push_back({name, v, nullptr, nullptr, nullptr, {}, {}});
}
void RestartState::addCount(const std::string& name, long long* v) {
  check(name);
  entries_.push_back({name, nullptr, v, nullptr, nullptr, {}, {}});
}
void RestartState::addDoubles(const std::string& name, std::vector<double>* v) {
  check(name);
  entries_.push_back({name, nullptr, nullptr, v, nullptr, {}, {}});
}
void RestartState::addCounts(const std::string& name, std::vector<long long>* v) {
  check(name);
  entries_.push_back({name, nullptr, nullptr, nullptr, v, {}, {}});
}
void RestartState::addText(const std::string& name, std::function<std::string()> save,
                           std::function<void(const std::string&)> load) {
  check(name);
  entries_.push_back({name, nullptr, nullptr, nullptr, nullptr, std::move(save), std::move(load)});
}

std::uint64_t hashEntity(GO gid, const double* values, int n) {
  // FNV-1a over the id and the values' bits, then a final mix: summed over entities modulo 2^64, the total does
  // not depend on the order, so on the partition.
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](std::uint64_t w) {
    for (int b = 0; b < 8; ++b) {
      h ^= (w >> (8 * b)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  mix(static_cast<std::uint64_t>(gid));
  for (int k = 0; k < n; ++k) {
    std::uint64_t w;
    std::memcpy(&w, &values[k], 8);
    mix(w);
  }
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  return h;
}

std::string writeCheckpoint(const std::string& dir, MPI_Comm comm, const CheckpointInfo& info, const RestartState& state,
                            const std::vector<CheckpointSet>& sets, int keep, std::uintmax_t* bytes) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string err;
  if (rank == 0) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) err = "output error: cannot create the checkpoint directory " + dir + ": " + ec.message();
  }
  agree(comm, err, ExitCode::Output);
  const std::string path = dir + "/" + checkpointName(info.step), tmp = path + ".tmp";
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  bool ok = true;
  {
    H5 fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fapl_mpio(fapl.id, comm, MPI_INFO_NULL);
    H5 f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id), H5Fclose);
    agree(comm, f.id < 0 ? "output error: cannot create the checkpoint " + tmp + " (is the disk full?)" : "",
          ExitCode::Output);
    attrLong(f.id, "format", kFormat);
    attrLong(f.id, "step", info.step);
    attrDouble(f.id, "time", info.time);
    attrLong(f.id, "ranks", info.ranks);
    attrLong(f.id, "nodes", info.nodes);
    attrLong(f.id, "points", info.points);
    attrLong(f.id, "mesh_fingerprint", static_cast<long long>(info.meshFingerprint));
    {
      H5 g(H5Gcreate2(f.id, "info", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      ok = writeGlobal(g.id, "version", H5T_NATIVE_CHAR, info.version.data(), static_cast<long long>(info.version.size()), rank) && ok;
      ok = writeGlobal(g.id, "input", H5T_NATIVE_CHAR, info.input.data(), static_cast<long long>(info.input.size()), rank) && ok;
    }
    {
      H5 g(H5Gcreate2(f.id, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      for (const auto& e : state.entries()) {
        if (e.d) ok = writeGlobal(g.id, e.name, H5T_NATIVE_DOUBLE, e.d, 1, rank) && ok;
        else if (e.c) ok = writeGlobal(g.id, e.name, H5T_NATIVE_LLONG, e.c, 1, rank) && ok;
        else if (e.dv) ok = writeGlobal(g.id, e.name, H5T_NATIVE_DOUBLE, e.dv->data(), static_cast<long long>(e.dv->size()), rank) && ok;
        else if (e.cv) ok = writeGlobal(g.id, e.name, H5T_NATIVE_LLONG, e.cv->data(), static_cast<long long>(e.cv->size()), rank) && ok;
        else {
          // Text may differ by rank (a writer's state lives on rank 0): rank 0's is written.
          const std::string s = e.saveText();
          long long n = static_cast<long long>(s.size());
          MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, comm);
          ok = writeGlobal(g.id, e.name, H5T_NATIVE_CHAR, s.data(), n, rank) && ok;
        }
      }
    }
    for (const CheckpointSet& set : sets) {
      H5 g(H5Gcreate2(f.id, set.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      long long n = static_cast<long long>(set.count), offset = 0, total = 0;
      MPI_Exscan(&n, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm);
      if (rank == 0) offset = 0;
      MPI_Allreduce(&n, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
      ok = writeRows(g.id, "global_id", H5T_NATIVE_LLONG, set.globalIds, n, offset, total, 1) && ok;
      std::vector<double> buf;
      for (const CheckpointColumn& c : set.columns) {
        buf.assign(set.count * static_cast<std::size_t>(c.components), 0.0);
        c.save(buf);
        ok = writeRows(g.id, c.name, H5T_NATIVE_DOUBLE, buf.data(), n, offset, total, c.components) && ok;
      }
    }
    ok = H5Fclose(f.id) >= 0 && ok;
    f.id = -1;
  }
  agree(comm, ok ? "" : "output error: cannot write the checkpoint " + tmp + " (is the disk full?)", ExitCode::Output);
  if (rank == 0) {
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) err = "output error: cannot rename " + tmp + " to " + path + ": " + ec.message();
    if (bytes) *bytes = fs::file_size(path, ec);
    auto all = listCheckpoints(dir);
    for (std::size_t i = 0; err.empty() && keep > 0 && i + static_cast<std::size_t>(keep) < all.size(); ++i)
      fs::remove(all[i].second, ec);
  }
  agree(comm, err, ExitCode::Output);
  return path;
}

std::string latestCheckpoint(const std::string& dir) {
  const auto all = listCheckpoints(dir);
  return all.empty() ? std::string() : all.back().second.string();
}

CheckpointInfo readCheckpointInfo(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5 f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (f.id < 0) throw Error(ExitCode::Input, formatFileError("restart", path, "not a readable HDF5 checkpoint"));
  CheckpointInfo info;
  try {
    if (readAttrLong(f.id, "format") != kFormat)
      throw Error(ExitCode::Input, formatFileError("restart", path, "checkpoint format " +
                                                   std::to_string(readAttrLong(f.id, "format")) + ", this HOTM reads format " +
                                                   std::to_string(kFormat)));
    info.step = readAttrLong(f.id, "step");
    info.time = readAttrDouble(f.id, "time");
    info.ranks = static_cast<int>(readAttrLong(f.id, "ranks"));
    info.nodes = readAttrLong(f.id, "nodes");
    info.points = readAttrLong(f.id, "points");
    info.meshFingerprint = static_cast<std::uint64_t>(readAttrLong(f.id, "mesh_fingerprint"));
    H5 g(H5Gopen2(f.id, "info", H5P_DEFAULT), H5Gclose);
    std::vector<char> s;
    long long rows = 0;
    int comps = 1;
    if (!readAll(g.id, "version", H5T_NATIVE_CHAR, s, rows, comps)) throw std::runtime_error("version");
    info.version.assign(s.begin(), s.end());
    if (!readAll(g.id, "input", H5T_NATIVE_CHAR, s, rows, comps)) throw std::runtime_error("input");
    info.input.assign(s.begin(), s.end());
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(ExitCode::Input, formatFileError("restart", path, std::string("incomplete checkpoint: no ") + e.what()));
  }
  return info;
}

void readCheckpoint(const std::string& path, MPI_Comm comm, const RestartState& state,
                    const std::vector<CheckpointSet>& sets) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::string err;
  H5 f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  agree(comm, f.id < 0 ? formatFileError("restart", path, "not a readable HDF5 checkpoint") : "", ExitCode::Input);
  const auto missing = [&](const std::string& what) {
    return formatFileError("restart", path, "the checkpoint has no " + what +
                                                " (it was written by another HOTM version or for another input)");
  };
  {
    H5 g(H5Gopen2(f.id, "state", H5P_DEFAULT), H5Gclose);
    for (const auto& e : state.entries()) {
      if (!err.empty()) break;
      long long rows = 0;
      int comps = 1;
      if (e.d || e.dv) {
        std::vector<double> v;
        if (!readAll(g.id, e.name, H5T_NATIVE_DOUBLE, v, rows, comps)) err = missing("state '" + e.name + "'");
        else if (e.d) *e.d = v.empty() ? 0.0 : v[0];
        else *e.dv = v;
      } else if (e.c || e.cv) {
        std::vector<long long> v;
        if (!readAll(g.id, e.name, H5T_NATIVE_LLONG, v, rows, comps)) err = missing("state '" + e.name + "'");
        else if (e.c) *e.c = v.empty() ? 0 : v[0];
        else *e.cv = v;
      } else {
        std::vector<char> v;
        if (!readAll(g.id, e.name, H5T_NATIVE_CHAR, v, rows, comps)) err = missing("state '" + e.name + "'");
        else e.loadText(std::string(v.begin(), v.end()));
      }
    }
  }
  agree(comm, err, ExitCode::Input);
  for (const CheckpointSet& set : sets) {
    H5 g(H5Gopen2(f.id, set.name.c_str(), H5P_DEFAULT), H5Gclose);
    std::vector<long long> gid;
    long long rows = 0;
    int comps = 1;
    if (g.id < 0 || !readAll(g.id, "global_id", H5T_NATIVE_LLONG, gid, rows, comps)) err = missing("set '" + set.name + "'");
    // Where each local entity is in the file.
    std::vector<std::size_t> at(set.count, 0);
    if (err.empty()) {
      std::unordered_map<long long, std::size_t> index;
      index.reserve(gid.size());
      for (std::size_t i = 0; i < gid.size(); ++i) index[gid[i]] = i;
      for (std::size_t i = 0; i < set.count && err.empty(); ++i) {
        const auto it = index.find(set.globalIds[i]);
        if (it == index.end())
          err = formatFileError("restart", path, "the checkpoint's " + set.name + " have no entity with global id " +
                                                     std::to_string(set.globalIds[i]) + ": the mesh differs");
        else at[i] = it->second;
      }
    }
    agree(comm, err, ExitCode::Input);
    for (const CheckpointColumn& c : set.columns) {
      std::vector<double> all, mine;
      if (!readAll(g.id, c.name, H5T_NATIVE_DOUBLE, all, rows, comps) || comps != c.components) {
        err = missing(set.name + " column '" + c.name + "' with " + std::to_string(c.components) + " components");
      } else {
        mine.resize(set.count * static_cast<std::size_t>(comps));
        for (std::size_t i = 0; i < set.count; ++i)
          std::copy_n(&all[at[i] * comps], comps, &mine[i * comps]);
      }
      agree(comm, err, ExitCode::Input);
      c.load(mine);
    }
  }
}

}  // namespace hotm

#include "io/Hotm_Output.hpp"

namespace hotm {

// The default of a writer that cannot continue its files: the restart stops before anything is written.
void Output::reopen(const std::string& runDirectory, const std::string& name, MPI_Comm, const std::string&) {
  throw Error(ExitCode::Input, formatFileError("restart", runDirectory, "the output writer '" + name +
                                               "' cannot continue its files after a restart (its Type has no restart support)"));
}

}  // namespace hotm
