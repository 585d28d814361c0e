// Output Type "XDMF": parallel HDF5 (one file, a group per output time) plus an XDMF 3 file with a temporal
// collection; at each time a spatial collection holds the nodes and the material points as Polyvertex point
// sets. Each rank writes its owned entries as one hyperslab at an MPI_Exscan offset; a `global_id` dataset in
// each set lets tools compare runs on different rank counts entry by entry. The .xmf is rewritten (to a temporary
// file, then renamed) after every snapshot, so a run that stops keeps a readable file up to its last good output.
#include <hdf5.h>
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/Hotm_Output.hpp"

namespace hotm {

namespace {

// Closes an HDF5 handle on scope exit, so that no error path leaves a file open (an open MPI-IO file would be
// closed by HDF5's atexit handler after MPI_Finalize).
class H5Handle {
 public:
  H5Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~H5Handle() {
    if (id_ >= 0) close_(id_);
  }
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }
  herr_t release() {  // close now and report the result
    const herr_t rc = id_ >= 0 ? close_(id_) : -1;
    id_ = -1;
    return rc;
  }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// All ranks learn whether any rank failed, and all throw the first failing rank's message: no rank is left
// waiting in the next collective call.
void agree(MPI_Comm comm, const std::string& localError) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int mine = localError.empty() ? size : rank;
  int first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return;
  std::string msg = localError;
  int n = static_cast<int>(msg.size());
  MPI_Bcast(&n, 1, MPI_INT, first, comm);
  msg.resize(static_cast<std::size_t>(n));
  MPI_Bcast(&msg[0], n, MPI_CHAR, first, comm);
  throw Error(ExitCode::Output, msg);
}

class XdmfOutput : public Output {
 public:
  static ParameterSchema schema() {
    ParameterSchema s(
        "Fields of nodes and material points in parallel HDF5 with an XDMF index, for ParaView (open the .xmf with "
        "the 'XDMF Reader' / Xdmf3ReaderS).");
    s.addInt("Step Interval", 0, "Write every this many steps (0: not by steps). The initial and final states are always written.")
        .nonNegative();
    s.addDouble("Time Interval", 0.0, "Write whenever simulated time has advanced by this much since the last output (0: not by time).", "s")
        .nonNegative();
    s.addBool("Material Points", true, "Also write the material points (position and fields).");
    return s;
  }

  explicit XdmfOutput(const Teuchos::ParameterList& p)
      : stepInterval_(p.get<int>("Step Interval")),
        timeInterval_(p.get<double>("Time Interval")),
        writePoints_(p.get<bool>("Material Points")) {}

  int stepInterval() const override { return stepInterval_; }
  double timeInterval() const override { return timeInterval_; }

  void open(const std::string& runDirectory, const std::string& name, MPI_Comm comm) override {
    comm_ = comm;
    MPI_Comm_rank(comm_, &rank_);
    dir_ = runDirectory;
    stem_ = name;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // we report errors ourselves
    const std::string path = dir_ + "/" + h5Name();
    H5Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fapl_mpio(fapl.get(), comm_, MPI_INFO_NULL);
    H5Handle f(H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, fapl.get()), H5Fclose);
    check(f.ok(), "cannot create the HDF5 file " + path);
  }

  void write(const Snapshot& s) override {
    const std::string path = dir_ + "/" + h5Name();
    Entry entry;
    entry.group = "/step_" + std::to_string(entries_.size());
    entry.time = s.time;
    entry.step = s.step;
    {
      H5Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
      H5Pset_fapl_mpio(fapl.get(), comm_, MPI_INFO_NULL);
      H5Handle f(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose);
      check(f.ok(), "cannot open the HDF5 file " + path);
      H5Handle g(H5Gcreate2(f.get(), entry.group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      check(g.ok(), "cannot create group " + entry.group + " in " + path);
      for (const PointSetView& set : s.sets) {
        if (set.name == "material_points" && !writePoints_) continue;
        H5Handle sg(H5Gcreate2(g.get(), set.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        check(sg.ok(), "cannot create group " + entry.group + "/" + set.name);
        long long n = static_cast<long long>(set.count), offset = 0, total = 0;
        MPI_Exscan(&n, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm_);
        if (rank_ == 0) offset = 0;
        MPI_Allreduce(&n, &total, 1, MPI_LONG_LONG, MPI_SUM, comm_);
        SetEntry se;
        se.name = set.name;
        se.count = total;
        se.topology = topologyDataset(f.get(), set.name, n, offset, total);
        writeDataset(sg.get(), "global_id", H5T_NATIVE_LLONG, set.globalIds, n, offset, total, 1);
        writeDataset(sg.get(), "position", H5T_NATIVE_DOUBLE, set.position, n, offset, total, 3);
        for (const FieldView& fv : set.fields) {
          writeDataset(sg.get(), fv.name.c_str(), H5T_NATIVE_DOUBLE, fv.data, n, offset, total, fv.components);
          se.fields.push_back({fv.name, fv.components});
        }
        entry.sets.push_back(se);
      }
      g.release();
      check(f.release() >= 0, "cannot close (flush) the HDF5 file " + path);
    }
    entries_.push_back(entry);
    std::string err;
    if (rank_ == 0) {
      try {
        writeXmf();
      } catch (const std::exception& e) {
        err = e.what();
      }
    }
    agree(comm_, err);
  }

  void close() override {}

  // One line per snapshot ("E group step time"), per set ("S name topology count") and per field ("F name comps").
  std::string restartState() const override {
    std::ostringstream os;
    os << std::hexfloat;
    for (const Entry& e : entries_) {
      os << "E " << e.group << ' ' << e.step << ' ' << e.time << '\n';
      for (const SetEntry& se : e.sets) {
        os << "S " << se.name << ' ' << se.topology << ' ' << se.count << '\n';
        for (const auto& f : se.fields) os << "F " << f.first << ' ' << f.second << '\n';
      }
    }
    return os.str();
  }

  void reopen(const std::string& runDirectory, const std::string& name, MPI_Comm comm, const std::string& state) override {
    comm_ = comm;
    MPI_Comm_rank(comm_, &rank_);
    dir_ = runDirectory;
    stem_ = name;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    entries_.clear();
    std::istringstream in(state);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::string tag, a, b;
      ls >> tag;
      if (tag == "E") {
        Entry e;
        ls >> e.group >> e.step >> a;
        e.time = std::strtod(a.c_str(), nullptr);
        entries_.push_back(e);
      } else if (tag == "S" && !entries_.empty()) {
        SetEntry se;
        ls >> se.name >> se.topology >> se.count;
        entries_.back().sets.push_back(se);
      } else if (tag == "F" && !entries_.empty() && !entries_.back().sets.empty()) {
        int c = 1;
        ls >> a >> c;
        entries_.back().sets.back().fields.push_back({a, c});
      }
    }
    // Snapshots written after the checkpoint go: their groups are unlinked (the space is not reclaimed).
    const std::string path = dir_ + "/" + h5Name();
    {
      H5Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
      H5Pset_fapl_mpio(fapl.get(), comm_, MPI_INFO_NULL);
      H5Handle f(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose);
      check(f.ok(), "cannot open the HDF5 file " + path + " to continue it");
      for (std::size_t k = entries_.size();; ++k) {
        const std::string g = "/step_" + std::to_string(k);
        if (H5Lexists(f.get(), g.c_str(), H5P_DEFAULT) <= 0) break;
        check(H5Ldelete(f.get(), g.c_str(), H5P_DEFAULT) >= 0, "cannot remove " + g + " from " + path);
      }
      check(f.release() >= 0, "cannot close (flush) the HDF5 file " + path);
    }
    std::string err;
    if (rank_ == 0) {
      try {
        writeXmf();
      } catch (const std::exception& e) {
        err = e.what();
      }
    }
    agree(comm_, err);
  }

  std::vector<std::string> files() const override { return {h5Name(), stem_ + ".xmf"}; }

 private:
  struct SetEntry {
    std::string name;
    std::string topology;  // HDF5 path of the connectivity
    long long count = 0;
    std::vector<std::pair<std::string, int>> fields;
  };
  struct Entry {
    std::string group;
    double time = 0;
    long long step = 0;
    std::vector<SetEntry> sets;
  };

  std::string h5Name() const { return stem_ + ".h5"; }

  // For collective HDF5 calls: all ranks agree on the outcome.
  void check(bool ok, const std::string& what) const {
    agree(comm_, ok ? std::string() : "output error: " + what + " (is the run directory writable, is the disk full?)");
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(ExitCode::Output, "output error: " + what + " (is the run directory writable, is the disk full?)");
  }

  // Polyvertex cells need a connectivity (0..N-1), or ParaView builds grids with no cells and draws nothing. It is
  // written once per distinct set size and shared by the snapshots.
  std::string topologyDataset(hid_t file, const std::string& set, long long n, long long offset, long long total) {
    const std::string name = "/topology_" + set + "_" + std::to_string(total);
    if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0) return name;
    std::vector<long long> ids(static_cast<std::size_t>(n));
    for (long long i = 0; i < n; ++i) ids[static_cast<std::size_t>(i)] = offset + i;
    writeDataset(file, name.c_str(), H5T_NATIVE_LLONG, ids.data(), n, offset, total, 1);
    return name;
  }

  // Collective: every rank calls it with its own hyperslab (possibly empty). HDF5 reports collective failures on
  // every rank; the errors are then agreed on so that all ranks throw.
  void writeDataset(hid_t group, const char* name, hid_t type, const void* data, long long n, long long offset,
                    long long total, int comps) {
    hsize_t dims[2] = {static_cast<hsize_t>(total), static_cast<hsize_t>(comps)};
    const int rank = comps == 1 ? 1 : 2;
    herr_t rc = -1;
    {
      H5Handle fspace(H5Screate_simple(rank, dims, nullptr), H5Sclose);
      H5Handle dset(H5Dcreate2(group, name, type, fspace.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
      if (dset.ok()) {
        hsize_t start[2] = {static_cast<hsize_t>(offset), 0},
                count[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(comps)};
        H5Handle mspace(H5Screate_simple(rank, count, nullptr), H5Sclose);
        if (n > 0) {
          H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
        } else {
          H5Sselect_none(fspace.get());
          H5Sselect_none(mspace.get());
        }
        H5Handle dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
        H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE);
        rc = H5Dwrite(dset.get(), type, mspace.get(), fspace.get(), dxpl.get(), n > 0 ? data : nullptr);
      }
    }
    agree(comm_, rc < 0 ? std::string("output error: cannot write dataset ") + name + " to " + dir_ + "/" + h5Name() +
                              " (is the disk full?)"
                        : std::string());
  }

  // Every name written into the XML is escaped (a writer, set or field name with & < > " ' stays readable XML);
  // the HDF5 paths inside DataItem text get the same treatment.
  static std::string esc(const std::string& v) {
    std::string o;
    for (char ch : v) {
      switch (ch) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        case '\'': o += "&apos;"; break;
        default: o += ch;
      }
    }
    return o;
  }

  void writeXmf() const {
    std::ostringstream x;
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"" << esc(stem_) << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    x.precision(17);
    for (const Entry& e : entries_) {
      x << "   <Grid Name=\"" << esc(e.group.substr(1)) << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
        << "    <Time Value=\"" << e.time << "\"/>\n";
      for (const SetEntry& s : e.sets) {
        const std::string base = esc(h5Name() + ":" + e.group + "/" + s.name + "/");
        x << "    <Grid Name=\"" << esc(s.name) << "\" GridType=\"Uniform\">\n"
          << "     <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << s.count << "\" NodesPerElement=\"1\">\n"
          << "      <DataItem Dimensions=\"" << s.count << "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">" << esc(h5Name() + ":" + s.topology) << "</DataItem>\n     </Topology>\n"
          << "     <Geometry GeometryType=\"XYZ\">\n"
          << "      <DataItem Dimensions=\"" << s.count << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
          << base << "position</DataItem>\n     </Geometry>\n"
          << "     <Attribute Name=\"global_id\" AttributeType=\"Scalar\" Center=\"Node\">\n"
          << "      <DataItem Dimensions=\"" << s.count << "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">" << base
          << "global_id</DataItem>\n     </Attribute>\n";
        for (const auto& f : s.fields) {
          const char* kind = f.second == 9 ? "Tensor" : f.second == 3 ? "Vector" : "Scalar";
          x << "     <Attribute Name=\"" << esc(f.first) << "\" AttributeType=\"" << kind
            << "\" Center=\"Node\">\n      <DataItem Dimensions=\"" << s.count
            << (f.second > 1 ? " " + std::to_string(f.second) : std::string())
            << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << base << esc(f.first)
            << "</DataItem>\n     </Attribute>\n";
        }
        x << "    </Grid>\n";
      }
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
    const std::string path = dir_ + "/" + stem_ + ".xmf", tmp = path + ".tmp";
    {
      std::ofstream out(tmp);
      out << x.str();
      if (!out) fail("cannot write " + tmp);
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) fail("cannot rename " + tmp + " to " + path + ": " + ec.message());
  }

  int stepInterval_ = 0;
  double timeInterval_ = 0;
  bool writePoints_ = true;
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0;
  std::string dir_, stem_;
  std::vector<Entry> entries_;
};

}  // namespace

HOTM_REGISTER(Output, XdmfOutput, "XDMF")

}  // namespace hotm
