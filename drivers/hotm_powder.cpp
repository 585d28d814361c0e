// hotm-powder: generates a powder bed from an XML "Generator" list and writes it (CSV, HDF5, XDMF, statistics)
// without simulating it. `hotm-powder --help`.
#include <Teuchos_DefaultSerialComm.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "core/Hotm_Error.hpp"
#include "core/Hotm_Initialize.hpp"
#include "core/Hotm_ParameterSchema.hpp"
#include "io/Hotm_InputReader.hpp"
#include "io/Hotm_RunDirectory.hpp"
#include "powder/Hotm_BedGenerator.hpp"

namespace {

const char* kUsage =
    "usage: hotm-powder [options] <input.xml>\n"
    "\n"
    "Generates a powder bed (size distribution, shapes, random insertion, DEM compaction) from the input's\n"
    "\"Generator\" list and writes it to the \"Output\" list's Run Directory: particles.csv, particles.h5,\n"
    "particles.xmf (ParaView: Point Gaussian or Glyph scaled by 'radius') and statistics.txt. Nothing is simulated.\n"
    "\n"
    "options:\n"
    "  --help             print this help and exit\n"
    "  --list-parameters  print every parameter of the input with its unit and default, and exit\n"
    "  --list-parameters-markdown  the same as Markdown tables (docs/powder_bed.md holds them)\n"
    "  --run-directory D  write into D instead of the input's Output/\"Run Directory\"\n"
    "  --quiet            print only errors\n"
    "\n"
    "exit codes: 0 success, 1 bad command line, 2 input error, 5 output error, 10 internal error\n";

std::shared_ptr<const hotm::ParameterSchema> inputSchema() {
  auto out = std::make_shared<hotm::ParameterSchema>("Where the bed is written.");
  out->addString("Run Directory", "Directory to write particles.csv, particles.h5, particles.xmf and statistics.txt "
                 "into; relative to the working directory.").isRequired().nonEmpty();
  out->addBool("Overwrite", false, "Replace an existing directory that a previous HOTM run made.");
  auto s = std::make_shared<hotm::ParameterSchema>("Input of hotm-powder: <ParameterList name=\"HOTM Powder\">.");
  s->addSublist("Generator", hotm::powder::generatorSchema(), true);
  s->addSublist("Output", out, true);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    hotm::initialize();
    std::string input, runDirectory;
    bool quiet = false;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--help" || a == "-h") {
        std::cout << kUsage;
        return 0;
      } else if (a == "--list-parameters") {
        std::cout << "hotm-powder input\n" << inputSchema()->describe(2);
        return 0;
      } else if (a == "--list-parameters-markdown") {
        std::cout << inputSchema()->markdown("`hotm-powder` input: `HOTM Powder`", 3);
        return 0;
      } else if (a == "--run-directory") {
        if (i + 1 >= argc) throw hotm::Error(hotm::ExitCode::Usage, "--run-directory needs a directory");
        runDirectory = argv[++i];
      } else if (a == "--quiet") {
        quiet = true;
      } else if (!a.empty() && a[0] == '-') {
        throw hotm::Error(hotm::ExitCode::Usage, "unknown option '" + a + "' (see hotm-powder --help)");
      } else if (input.empty()) {
        input = a;
      } else {
        throw hotm::Error(hotm::ExitCode::Usage, "more than one input file given ('" + input + "' and '" + a + "')");
      }
    }
    if (input.empty()) throw hotm::Error(hotm::ExitCode::Usage, "no input file given\n" + std::string(kUsage));
    Teuchos::SerialComm<int> comm;
    auto params = hotm::readInputFile(input, comm);
    const hotm::InputContext ctx{input, {"HOTM Powder"}};
    // The generator list is validated in generateBed; here only the output and the unknown entries at the top.
    {
      Teuchos::ParameterList top(*params);
      inputSchema()->validate(top, ctx);  // on a copy: "Generator" is validated again, with its own checks, below
    }
    Teuchos::ParameterList& output = params->sublist("Output");
    if (!runDirectory.empty()) output.set("Run Directory", runDirectory);
    const std::string dir = output.get<std::string>("Run Directory");
    const bool overwrite = output.get<bool>("Overwrite", false);
    hotm::checkRunDirectory(dir, overwrite, ctx.child("Output"));
    // Staged (and locked) before the bed is generated, so that a second run into the same directory stops at
    // once; swapped in once written (io/Hotm_RunDirectory.hpp).
    hotm::RunDirectory runDir;
    const std::string out = runDir.stage(dir, overwrite);

    hotm::powder::GenerationReport report;
    const hotm::InputContext gctx = ctx.child("Generator");
    const hotm::powder::ParticleBed bed =
        hotm::powder::generateBed(params->sublist("Generator"), gctx, &report, quiet ? nullptr : &std::cout);

    hotm::powder::writeParticleCsv(out + "/particles.csv", bed);
    hotm::powder::writeParticleHdf5(out + "/particles.h5", bed);
    hotm::powder::writeParticleXdmf(out + "/particles.xmf", "particles.h5", bed);
    const bool periodic = params->sublist("Generator").get<std::string>("Sides", "Walls") == "Periodic";
    const hotm::powder::BedStatistics st = hotm::powder::computeStatistics(bed, report.layerThickness, periodic);
    std::string text = hotm::powder::formatStatistics(st);
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "insertion: %lld attempts, %lld OBB tests, %lld sphere tests, %.3f core-s; packing after insertion %.4f\n",
                  (long long)report.insertionAttempts, (long long)report.obbTests, (long long)report.sphereTests,
                  report.insertionCpuSeconds, report.insertedDensity);
    text += buf;
    if (report.compacted) {
      const auto& c = report.compaction;
      std::snprintf(buf, sizeof buf,
                    "DEM: %s after %lld steps (%.4e s simulated, time step %.3e s); packing %.4f, rms speed %.2e m/s; %.3f core-s, "
                    "%.3e particle-steps per core-s, %.3e contact checks per core-s, %lld list builds\n",
                    hotm::powder::stopReasonText(c.reason), (long long)c.steps, c.time, report.timeStep, c.density,
                    c.rmsSpeed, c.cpuSeconds, c.cpuSeconds > 0 ? double(st.particles) * double(c.steps) / c.cpuSeconds : 0.0,
                    c.cpuSeconds > 0 ? double(c.contactChecks) / c.cpuSeconds : 0.0, (long long)c.listBuilds);
      text += buf;
      if (report.targetDensity > 0 && c.reason != hotm::powder::StopReason::Target) {
        std::snprintf(buf, sizeof buf, "warning: the target packing density %.4f was not reached (%.4f)\n",
                      report.targetDensity, c.density);
        text += buf;
      }
    }
    {
      std::ofstream stats(out + "/statistics.txt");
      stats << text;
      if (!stats) throw hotm::Error(hotm::ExitCode::Output, hotm::formatFileError("output", dir + "/statistics.txt", "writing failed"));
    }
    runDir.commit();
    if (!quiet) std::cout << text << "written: " << dir << "/particles.{csv,h5,xmf}, statistics.txt\n";
  } catch (const hotm::Error& e) {
    std::cerr << "hotm: " << e.what() << std::endl;
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    std::cerr << "hotm: internal error: " << e.what() << std::endl;
    return static_cast<int>(hotm::ExitCode::Internal);
  }
  return 0;
}
