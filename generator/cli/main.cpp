// kedyn CLI (docs/cli.md):
//   kedyn generate ROBOT.yaml -o DIR [--bake] [--name N] [--no-cse]
//   kedyn report   ROBOT.yaml [--bake] [--no-cse]
//   kedyn check    ROBOT.yaml [--plot FILE.svg [--radius R] [--view auto|top|front|side]]
//   kedyn identify ROBOT.yaml DATA.csv [--validate CHECK.csv] [-o RESULT.json] [--joints] [--unweighted]
//   kedyn --version           (or kedyn version): "kedyn x.y.z", as in the emitted files
// Exit codes:
//   0  success
//   1  bad robot file (FILE:LINE:COL: message on stderr); for identify also a
//      bad data file (the same form) or data that cannot give an estimate
//   2  bad usage (with the usage text)
//   3  an output could not be written (generate's files, check's --plot
//      file, identify's -o file); nothing of it is left behind
//   4  internal error of kedyn (a bug: please report)
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include "emit/emit_cpp.hpp"
#include "identify/errors.hpp"
#include "identify/identify.hpp"
#include "model/error.hpp"
#include "model/read_robot.hpp"
#include "check/home_check.hpp"
#include "check/plot_svg.hpp"
#include "pipeline.hpp"

namespace fs = std::filesystem;

namespace {

constexpr const char* usage =
    "usage: kedyn generate ROBOT.yaml -o DIR [--bake] [--name N] [--no-cse]\n"
    "       kedyn report   ROBOT.yaml [--bake] [--no-cse]\n"
    "       kedyn check    ROBOT.yaml [--plot FILE.svg [--radius R] [--view auto|top|front|side]]\n"
    "       kedyn identify ROBOT.yaml DATA.csv [--validate CHECK.csv] [-o RESULT.json] [--joints] [--unweighted]\n"
    "       kedyn --version\n"
    "exit: 0 ok, 1 bad robot file (identify: or bad data file, unusable fit), 2 bad usage,\n"
    "      3 an output could not be written, 4 internal error\n";

enum Exit { ok = 0, bad_robot_file = 1, usage_error = 2, write_failed = 3, internal_error = 4 };

int bad_usage(const std::string& why) {
  std::cerr << "kedyn: " << why << "\n" << usage;
  return usage_error;
}

// All outputs are written beside their final names first, then renamed: an
// error leaves no partial output, and removes the directories it created.
bool write_all(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  std::error_code ec;
  // the directories that create_directories will make, deepest first
  std::vector<fs::path> created;
  for (fs::path p = fs::absolute(dir, ec); !ec && !p.empty() && p != p.parent_path(); p = p.parent_path()) {
    const bool missing = !fs::exists(p, ec) && !ec;  // not found: not an error it cannot tell
    if (!missing) break;
    created.push_back(p);
  }
  std::vector<fs::path> temps;
  auto fail = [&](const fs::path& what) {
    for (const auto& t : temps) fs::remove(t, ec);
    for (const auto& d : created) fs::remove(d, ec);  // only removes what is still empty
    std::cerr << "kedyn: cannot write " << what.string() << "\n";
    return false;
  };
  fs::create_directories(dir, ec);
  if (ec) return fail(dir);
  for (const auto& [name, text] : files) {
    // a directory in the way would fail the rename after others were done
    if (fs::is_directory(dir / name, ec)) return fail(dir / name);
    const fs::path tmp = dir / ("." + name + ".tmp");
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    temps.push_back(tmp);
    if (!out) return fail(dir / name);
  }
  for (size_t i = 0; i < files.size(); ++i) {
    fs::rename(temps[i], dir / files[i].first, ec);
    if (ec) return fail(dir / files[i].first);
  }
  return true;
}

// One file, written to FILE.tmp and then renamed onto FILE.
bool write_file(const fs::path& file, const std::string& text) {
  std::error_code ec;
  const fs::path tmp = fs::path(file.string() + ".tmp");
  std::ofstream out(tmp, std::ios::binary);
  out << text;
  out.close();
  if (!out || (fs::rename(tmp, file, ec), ec)) {
    fs::remove(tmp, ec);
    std::cerr << "kedyn: cannot write " << file.string() << "\n";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return bad_usage("missing command");
  const std::string command = args[0];
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << usage;
    return ok;
  }
  if (command == "--version" || command == "version") {
    if (args.size() > 1) return bad_usage(command + " takes no argument");
    std::cout << kedyn::generator_version() << "\n";
    return ok;
  }
  if (command != "generate" && command != "report" && command != "check" && command != "identify")
    return bad_usage("unknown command '" + command + "'");
  std::string robot_file, out_dir, plot_file;  // out_dir: identify's RESULT.json
  kedyn::IdentifyOptions identify_options;
  std::string identify_option;  // the last of --validate, --joints, --unweighted
  kedyn::GenerateOptions options;
  kedyn::PlotOptions plot_options;
  std::string plot_option;  // --radius or --view, which need --plot
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" || a == "--name" || a == "--plot") {
      if (i + 1 >= args.size() || (a == "--plot" && args[i + 1].empty())) return bad_usage(a + " needs a value");
      (a == "-o" ? out_dir : a == "--plot" ? plot_file : options.name) = args[++i];
    } else if (a == "--radius" || a == "--view") {
      if (i + 1 >= args.size()) return bad_usage(a + " needs a value");
      const std::string& value = args[++i];
      plot_option = a;
      if (a == "--radius") {
        const auto r = kedyn::parse_plot_radius(value);
        if (!r) return bad_usage("--radius must be a positive finite length in metres, not '" + value + "'");
        plot_options.radius = *r;
      } else {
        const auto v = kedyn::parse_plot_view(value);
        if (!v) return bad_usage("--view must be auto, top, front or side, not '" + value + "'");
        plot_options.view = *v;
      }
    } else if (a == "--validate") {
      if (i + 1 >= args.size() || args[i + 1].empty()) return bad_usage(a + " needs a value");
      identify_option = a;
      identify_options.validate_file = args[++i];
    } else if (a == "--joints" || a == "--unweighted") {
      identify_option = a;
      if (a == "--joints") identify_options.joints = true;
      else identify_options.weighted = false;
    } else if (a == "--bake") {
      options.bake = true;
    } else if (a == "--no-cse") {
      options.cse = false;
    } else if (!a.empty() && a[0] == '-') {
      return bad_usage("unknown option '" + a + "'");
    } else if (robot_file.empty()) {
      robot_file = a;
    } else if (command == "identify" && identify_options.data_file.empty()) {
      identify_options.data_file = a;
    } else {
      return bad_usage("unexpected argument '" + a + "'");
    }
  }
  if (robot_file.empty()) return bad_usage("missing ROBOT.yaml");
  if (command == "identify" && identify_options.data_file.empty()) return bad_usage("missing DATA.csv");
  if (command == "generate" && out_dir.empty()) return bad_usage("generate needs -o DIR");
  if (command != "generate" && command != "identify" && !out_dir.empty())
    return bad_usage("-o is only for generate and identify");
  if (command != "identify" && !identify_option.empty()) return bad_usage(identify_option + " is only for identify");
  if (command != "check" && !plot_file.empty()) return bad_usage("--plot is only for check");
  if (!plot_option.empty() && plot_file.empty()) return bad_usage(plot_option + " needs --plot");
  if (!options.name.empty() && !std::regex_match(options.name, std::regex("[A-Za-z_][A-Za-z0-9_]*")))
    return bad_usage("--name must be a C++ identifier");

  try {
    std::vector<std::string> warnings;
    const kedyn::Model model = kedyn::read_robot_file(robot_file, &warnings);
    for (const auto& w : warnings) std::cerr << w << "\n";
    const std::string source = fs::path(robot_file).filename().string();
    // check and identify emit nothing: only what they evaluate is derived
    if (command == "check") options.only = {"fdm"};
    if (command == "identify") options.only = {"fdm", "regressor_base", "from_joints"};
    const kedyn::Generated g = kedyn::generate(model, options, source);
    const kedyn::HomeCheck home = kedyn::check_home(*g.derivation, g.slp("idm"), &g.slp("fdm"));
    for (const auto& o : g.omitted) std::cerr << robot_file << ": warning: the kernel has no " << o << "\n";
    if (command == "identify") {
      const kedyn::IdentifyProblem problem = kedyn::identify_problem(g);
      const kedyn::IdentifyOutcome result = kedyn::run_identify(problem, identify_options, std::cerr);
      // the file first: a failed write prints no estimate
      if (!out_dir.empty() && !write_file(out_dir, result.json)) return write_failed;
      std::cout << result.summary;
      return ok;
    }
    if (command == "report") {
      std::cout << g.report_md;
      return ok;
    }
    if (command == "check") {
      // the picture first: an error in it leaves no file and no "ok"
      if (!plot_file.empty() && !write_file(plot_file, kedyn::plot_svg(*g.derivation, g.slp("idm"), plot_options)))
        return write_failed;
      std::cout << robot_file << ": ok: " << model.legs.size() << " legs, " << g.derivation->layout.actuators().size()
                << " actuators, " << g.derivation->rows.size() << " motion directions, "
                << g.function("idm").ops.total.arithmetic() << " arithmetic operations\n";
      if (home.poses == 0) {
        std::cout << "  no home: given, so the numerical checks (legs close, A full rank) were skipped\n";
      } else {
        std::cout << "  legs close, A has full rank and the fdm holds the static pose at home and " << home.poses - 1
                  << " poses near it\n";
      }
      if (!plot_file.empty()) std::cout << "  plot written to " << plot_file << "\n";
      return ok;
    }
    const std::string n = g.emit.name;
    if (!write_all(out_dir, {{n + "_idm.hpp", g.kernel.header},
                             {n + "_idm.h", g.kernel.c_header},
                             {n + "_idm.cpp", g.kernel.source},
                             {n + ".report.json", g.report_json},
                             {n + ".report.md", g.report_md}}))
      return write_failed;
    return ok;
  } catch (const kedyn::RobotFileError& e) {
    std::cerr << e.formatted() << "\n";
    return bad_robot_file;
  } catch (const kedyn::DataFileError& e) {
    std::cerr << e.formatted() << "\n";
    return bad_robot_file;
  } catch (const kedyn::IdentifyError& e) {
    std::cerr << e.what() << "\n";
    return bad_robot_file;
  } catch (const std::exception& e) {
    std::cerr << robot_file << ": internal error of kedyn (please report): " << e.what() << "\n";
    return internal_error;
  } catch (...) {
    std::cerr << robot_file << ": internal error of kedyn (please report): an unknown exception\n";
    return internal_error;
  }
}
