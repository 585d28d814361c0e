// Every name the XDMF writer puts into the .xmf is escaped: a field named with & < > " ' (a plugin's, say)
// still gives well-formed XML whose attribute reads back as the name. Collective: every rank writes one point.
#include <gtest/gtest.h>
#include <mpi.h>

#include <Teuchos_FileInputSource.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Teuchos_XMLObject.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/Hotm_Output.hpp"

namespace {

TEST(XdmfOutput, NamesAreEscaped) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  std::string dir(4096, '\0');
  if (rank == 0) {
    std::string t = (std::filesystem::temp_directory_path() / "hotm_ut_xdmf_XXXXXX").string();
    dir = ::mkdtemp(&t[0]);
    dir.resize(4096, '\0');
  }
  MPI_Bcast(&dir[0], 4096, MPI_CHAR, 0, MPI_COMM_WORLD);
  dir = dir.c_str();

  Teuchos::ParameterList p;
  p.set("Type", std::string("XDMF"));
  auto out = hotm::Registry<hotm::Output>::instance().create(p, hotm::InputContext{"test", {"HOTM", "Output", "f"}});
  out->open(dir, "fields", MPI_COMM_WORLD);
  const std::string odd = "a&b<c>d\"e'f";
  std::vector<long long> ids = {rank};
  std::vector<double> x = {double(rank), 0, 0}, v = {1.0 + rank};
  hotm::Snapshot s;
  hotm::PointSetView ps;
  ps.name = "nodes";
  ps.count = 1;
  ps.globalIds = ids.data();
  ps.position = x.data();
  ps.fields = {{odd, 1, v.data()}};
  s.sets = {ps};
  out->write(s);
  out->close();

  if (rank == 0) {
    Teuchos::FileInputSource src(dir + "/fields.xmf");
    Teuchos::XMLObject xml;
    ASSERT_NO_THROW(xml = src.getObject()) << "the .xmf is not well-formed XML";
    std::vector<std::string> names;
    std::function<void(const Teuchos::XMLObject&)> walk = [&](const Teuchos::XMLObject& o) {
      if (o.getTag() == "Attribute" && o.hasAttribute("Name")) names.push_back(o.getAttribute("Name"));
      for (int i = 0; i < o.numChildren(); ++i) walk(o.getChild(i));
    };
    walk(xml);
    EXPECT_NE(std::find(names.begin(), names.end(), odd), names.end()) << "the field's name did not read back";
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
}

}  // namespace
