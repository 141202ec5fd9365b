// SPDX-License-Identifier: GPL-3.0-or-later
// The Princeton Segmentation Benchmark, run the benchmark's way: every method on every mesh,
// scored against all of that mesh's human segmentations with the benchmark's metrics, averaged
// per mesh, per category, and over categories (the headline).
//
//   psb_benchmark --psb DIR [options]          (psb_benchmark --help)

#include <tools/command_line.h>
#include <tools/input_mesh.h>
#include <tools/output_files.h>
#include <tools/per_face_files.h>
#include <tools/sdf_segmentation.h>
#include <tools/stopwatch.h>

#include <CGAL_ext/Segmentation_evaluation/segmentation_metrics.h>
#include <CGAL_ext/poisson_segmentation.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

const char* const description =
    "DIR is an unpacked benchmark (<id>.off and Benchmark/<id>/<id>_<k>.seg) or the folder of the\n"
    "archives (off/*.tar.xz, seg/*.tar.xz, MANIFEST.tsv), which is unpacked into --cache.\n"
    "The library's parameters below set poisson, paper and gorelick (defaults: the library's).";

const std::vector<std::string> psb_categories = {"Human", "Cup",   "Glasses",   "Airplane", "Ant",  "Chair", "Octopus",
                                                 "Table", "Teddy", "Hand",      "Plier",    "Fish", "Bird",  "Spring",
                                                 "Armadillo", "Bust", "Mech", "Bearing", "Vase", "FourLeg"};

struct Options
{
  std::string psb, cache = "psb-data", manifest, markdown, csv, per_mesh;
  std::vector<std::string> methods = {"poisson", "paper", "gorelick", "sdf", "one-segment", "human"};
  std::vector<std::string> categories;
  int per_category = 0, skip_per_category = 0, jobs = 1;
  tools::Parameter_values parameters; // of poisson, paper and gorelick; unset: the library's default
};

std::vector<std::string> split(const std::string& s, char sep)
{
  std::vector<std::string> r;
  std::stringstream ss(s);
  std::string item;
  while(std::getline(ss, item, sep))
    if(!item.empty()) r.push_back(item);
  return r;
}

struct Model
{
  int id = 0;
  std::string category, mesh;
  std::vector<std::string> human;
  int target_segments = 0;
};

struct Score
{
  CGAL_ext::Segmentation_scores s;
  double parts = 0, seconds = 0;
  bool ok = false;
  std::string error;
};

// Runs `method` on one model; returns the per-mesh score.
Score run_method(const Options& o, const std::string& method, const Model& m, tools::Input_mesh& in,
                 const std::vector<double>& area, const std::vector<std::vector<std::size_t>>& humans)
{
  using Face = tools::Mesh::Face_index;
  namespace P = CGAL_ext::parameters;
  std::vector<std::size_t> labels(in.mesh.number_of_faces(), 0);
  const tools::Stopwatch clock;
  if(method == "human") {
    // Leave one out: each human segmentation against the others, averaged.
    Score total;
    if(humans.size() < 2) {
      total.error = "fewer than two human segmentations";
      return total;
    }
    std::vector<CGAL_ext::Segmentation_scores> each;
    for(std::size_t i = 0; i < humans.size(); ++i) {
      std::vector<std::vector<std::size_t>> others;
      for(std::size_t j = 0; j < humans.size(); ++j)
        if(j != i) others.push_back(humans[j]);
      each.push_back(CGAL_ext::mean_over_references(in.mesh, humans[i], others, area, in.input_face));
      total.parts += static_cast<double>(CGAL_ext::number_of_parts(humans[i])) / humans.size();
    }
    total.s = CGAL_ext::mean_scores(each);
    total.ok = true;
    return total;
  }
  if(method == "poisson" || method == "paper" || method == "gorelick") {
    auto label_map = in.mesh.add_property_map<Face, std::size_t>("f:psb_label", 0).first;
    // Unset: the library's defaults, the strategy's where they depend on it.
    tools::Parameter_values v = o.parameters;
    v.decomposition_strategy = method == "paper" ? CGAL_ext::Decomposition_strategy::PAPER
                                                 : CGAL_ext::Decomposition_strategy::ALL_BRANCHES;
    if(method == "gorelick") v.segmentation_method = CGAL_ext::Segmentation_method::GORELICK;
    CGAL_ext::poisson_segmentation(in.mesh, label_map, tools::named_parameters(v));
    for(Face f : in.mesh.faces()) labels[f.idx()] = label_map[f];
    in.mesh.remove_property_map(label_map);
  } else if(method == "sdf" || method == "sdf-k") {
    labels = tools::sdf_segmentation(in.mesh, method == "sdf-k" && m.target_segments > 0
                                                  ? static_cast<std::size_t>(m.target_segments)
                                                  : 5)
                 .labels;
  } else if(method != "one-segment") {
    Score s;
    s.error = "unknown method " + method;
    return s;
  }
  const double seconds = clock.seconds();
  const std::vector<std::size_t> per_input = tools::per_input_face_label(in, labels);
  Score s;
  s.s = CGAL_ext::mean_over_references(in.mesh, per_input, humans, area, in.input_face);
  s.parts = static_cast<double>(CGAL_ext::number_of_parts(per_input));
  s.seconds = seconds;
  s.ok = true;
  return s;
}

std::string fmt(double v, int precision = 3)
{
  if(!std::isfinite(v)) return "-";
  if(std::abs(v) < 5e-7) v = 0; // no "-0.000"
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v;
  return s.str();
}

// The command line; throws `tools::Option_error` on a bad one. `--help` prints the usage and exits.
Options parse_options(int argc, char** argv)
{
  Options o;
  CLI::App app(description, "psb_benchmark");
  tools::prepare_command_line(app, "usage: psb_benchmark --psb DIR [options]");
  const auto list = [](std::vector<std::string>& target) {
    return [&target](const std::string& text) { target = split(text, ','); };
  };
  const auto whole = [](int& target, int lo, const char* flag) {
    return [&target, lo, flag](const std::string& text) {
      target = static_cast<int>(tools::number_from_text(text, true, lo, 1 << 30, false, false, flag));
    };
  };
  app.add_option("--psb", o.psb, "the benchmark (required)")->type_name("DIR")->required();
  app.add_option_function<std::string>("--methods", list(o.methods),
                                       "comma-separated, from: poisson (ours, defaults), paper (the paper's\n"
                                       "strategy), gorelick (60% baseline), sdf (CGAL's SDF segmentation at its\n"
                                       "defaults), sdf-k (SDF with the benchmark's segment count per model:\n"
                                       "ours has no target count, its parts come from the exit test),\n"
                                       "one-segment, human (each human segmentation against the others)\n"
                                       "(default poisson,paper,gorelick,sdf,one-segment,human)")
      ->type_name("LIST");
  app.add_option_function<std::string>("--categories", list(o.categories), "only these categories (default all)")
      ->type_name("LIST");
  app.add_option_function<std::string>("--per-category", whole(o.per_category, 0, "--per-category"),
                                       "at most N meshes per category (default all)")
      ->type_name("N");
  app.add_option_function<std::string>("--skip-per-category", whole(o.skip_per_category, 0, "--skip-per-category"),
                                       "leave out the first N meshes of each category (a validation split)")
      ->type_name("N");
  app.add_option_function<std::string>("--jobs", whole(o.jobs, 1, "--jobs"),
                                       "meshes in parallel (default 1, for honest times)")
      ->type_name("N");
  app.add_option("--markdown", o.markdown, "per-category tables and the headline, Markdown")->type_name("FILE");
  app.add_option("--csv", o.csv, "per-category rows, CSV")->type_name("FILE");
  app.add_option("--per-mesh", o.per_mesh, "per-mesh rows, CSV")->type_name("FILE");
  app.add_option("--cache", o.cache, "where archives are unpacked (default ./psb-data)")->type_name("DIR");
  app.add_option("--manifest", o.manifest, "MANIFEST.tsv (default: DIR/MANIFEST.tsv or DIR/../MANIFEST.tsv)")
      ->type_name("FILE");
  for(const char* group : {"segmentation", "signature", "input", "experimental"})
    tools::add_parameter_options(app, o.parameters, tools::BENCHMARK, group, std::string("parameters: ") + group);
  tools::parse_command_line(app, argc, argv);
  return o;
}

// The models to score, with their meshes and human segmentations: the archives unpacked into
// the cache when given their folder, the manifest's categories, the selection of the options.
std::vector<Model> select_models(Options& o)
{
  // Unpack the archives when given their folder.
  std::string root = o.psb;
  if(fs::is_directory(o.psb + "/off") && fs::is_directory(o.psb + "/seg")) {
    root = o.cache;
    if(!fs::exists(root + "/Benchmark")) {
      fs::create_directories(root);
      for(const char* sub : {"off", "seg"})
        for(const auto& entry : fs::directory_iterator(o.psb + "/" + sub)) {
          const std::string cmd = "tar xJf '" + entry.path().string() + "' -C '" + root + "'";
          if(std::system(cmd.c_str()) != 0) throw std::runtime_error("cannot unpack " + entry.path().string());
        }
    }
    if(o.manifest.empty()) o.manifest = o.psb + "/MANIFEST.tsv";
  }
  if(o.manifest.empty())
    for(const std::string& candidate : {o.psb + "/MANIFEST.tsv", o.psb + "/../MANIFEST.tsv"})
      if(fs::exists(candidate)) o.manifest = candidate;

  // The models: from the manifest, or every <id>.off with its category by PSB numbering.
  std::vector<Model> models;
  if(!o.manifest.empty()) {
    std::ifstream in(o.manifest);
    std::string line;
    std::getline(in, line);
    while(std::getline(in, line)) {
      const auto cols = split(line, '\t');
      if(cols.size() < 2) continue;
      models.push_back({std::stoi(cols[0]), cols[1], "", {}, 0});
    }
  } else {
    for(const auto& entry : fs::directory_iterator(root))
      if(entry.path().extension() == ".off") {
        const int id = std::stoi(entry.path().stem().string());
        models.push_back({id, psb_categories[static_cast<std::size_t>((id - 1) / 20) % psb_categories.size()], "", {}, 0});
      }
    std::sort(models.begin(), models.end(), [](const Model& a, const Model& b) { return a.id < b.id; });
  }
  // The benchmark's segment counts per model (line i: model i), for the -k methods.
  std::vector<int> nseg;
  for(const std::string& candidate : {o.psb + "/parameters/nSeg-ByModel.txt", o.psb + "/../parameters/nSeg-ByModel.txt"})
    if(fs::exists(candidate) && nseg.empty()) {
      std::ifstream in(candidate);
      double v;
      while(in >> v) nseg.push_back(static_cast<int>(std::lround(v)));
    }
  std::map<std::string, int> taken, seen;
  std::vector<Model> selected;
  for(Model& m : models) {
    if(!o.categories.empty() && std::find(o.categories.begin(), o.categories.end(), m.category) == o.categories.end())
      continue;
    if(seen[m.category]++ < o.skip_per_category) continue;
    if(o.per_category > 0 && taken[m.category] >= o.per_category) continue;
    m.mesh = root + "/" + std::to_string(m.id) + ".off";
    const std::string dir = root + "/Benchmark/" + std::to_string(m.id);
    if(!fs::exists(m.mesh) || !fs::is_directory(dir)) continue;
    for(const auto& entry : fs::directory_iterator(dir))
      if(entry.path().extension() == ".seg") m.human.push_back(entry.path().string());
    std::sort(m.human.begin(), m.human.end());
    if(m.human.empty()) continue;
    if(m.id >= 1 && static_cast<std::size_t>(m.id) <= nseg.size()) m.target_segments = nseg[m.id - 1];
    ++taken[m.category];
    selected.push_back(m);
  }
  if(selected.empty()) throw std::runtime_error("no benchmark model found under " + root);
  return selected;
}

// Every model by every method, `o.jobs` models at a time, with a progress line per model.
std::vector<std::vector<Score>> score_models(const Options& o, const std::vector<Model>& selected)
{
  // Every model, every method; interleaved so that slow phases of the machine hit all alike.
  std::vector<std::vector<Score>> scores(selected.size(), std::vector<Score>(o.methods.size()));
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex print;
  const tools::Stopwatch clock;
  auto worker = [&]() {
    for(std::size_t i; (i = next++) < selected.size();) {
      const Model& m = selected[i];
      try {
        tools::Input_mesh in = tools::read_input_mesh(m.mesh);
        if(in.mesh.number_of_faces() != in.polygons.size())
          throw std::runtime_error(m.mesh + ": not a triangle mesh");
        std::vector<std::vector<std::size_t>> humans;
        for(const auto& h : m.human) humans.push_back(tools::read_segmentation(h, in.polygons.size()));
        // Areas by input face for the Hamming distance.
        const std::vector<double> input_area = tools::input_face_areas(in);
        for(std::size_t k = 0; k < o.methods.size(); ++k) {
          try {
            scores[i][k] = run_method(o, o.methods[k], m, in, input_area, humans);
          } catch(const std::exception& e) {
            scores[i][k].error = tools::message_with_flag(e);
          }
        }
      } catch(const std::exception& e) {
        for(auto& s : scores[i]) s.error = tools::message_with_flag(e);
      }
      const std::size_t d = ++done;
      const double elapsed = clock.seconds();
      std::lock_guard<std::mutex> lock(print);
      std::cerr << "[" << d << "/" << selected.size() << "] " << m.category << " " << m.id;
      for(std::size_t k = 0; k < o.methods.size(); ++k)
        std::cerr << "  " << o.methods[k] << " " << (scores[i][k].ok ? fmt(scores[i][k].s.rand_error) : "error");
      std::cerr << "  (" << fmt(elapsed * (selected.size() - d) / d, 0) << " s left)\n";
      for(std::size_t k = 0; k < o.methods.size(); ++k)
        if(!scores[i][k].ok) std::cerr << "  " << o.methods[k] << ": " << scores[i][k].error << '\n';
    }
  };
  std::vector<std::thread> threads;
  for(int t = 0; t < o.jobs; ++t) threads.emplace_back(worker);
  for(auto& t : threads) t.join();
  return scores;
}

// Per-category means, the headline (the mean over categories), and the files asked for.
void report(const Options& o, const std::vector<Model>& selected, const std::vector<std::vector<Score>>& scores)
{
  // Per category means; the headline is the mean over categories.
  std::vector<std::string> categories;
  for(const Model& m : selected)
    if(std::find(categories.begin(), categories.end(), m.category) == categories.end()) categories.push_back(m.category);
  struct Row
  {
    double v[9] = {0};
    int n = 0, cd_n = 0;
  };
  std::vector<std::map<std::string, Row>> table(o.methods.size());
  for(std::size_t i = 0; i < selected.size(); ++i)
    for(std::size_t k = 0; k < o.methods.size(); ++k) {
      const Score& s = scores[i][k];
      if(!s.ok) continue;
      Row& r = table[k][selected[i].category];
      const double vals[9] = {s.s.rand_error, s.s.cut_discrepancy, s.s.hamming, s.s.hamming_rm, s.s.hamming_rf,
                              s.s.gce, s.s.lce, s.parts, s.seconds};
      for(int c = 0; c < 9; ++c)
        if(c != 1) r.v[c] += vals[c];
      if(std::isfinite(s.s.cut_discrepancy)) {
        r.v[1] += s.s.cut_discrepancy;
        ++r.cd_n;
      }
      ++r.n;
    }
  auto mean_of = [&](const Row& r, int c) {
    if(c == 1) return r.cd_n ? r.v[1] / r.cd_n : std::numeric_limits<double>::quiet_NaN();
    return r.n ? r.v[c] / r.n : std::numeric_limits<double>::quiet_NaN();
  };
  const char* names[9] = {"1-RI", "CD", "HD", "Rm", "Rf", "GCE", "LCE", "parts", "seconds"};
  std::vector<std::vector<double>> headline(o.methods.size(), std::vector<double>(9, 0));
  for(std::size_t k = 0; k < o.methods.size(); ++k)
    for(int c = 0; c < 9; ++c) {
      double sum = 0;
      int n = 0;
      for(const auto& cat : categories) {
        const double v = mean_of(table[k][cat], c);
        if(std::isfinite(v)) {
          sum += v;
          ++n;
        }
      }
      headline[k][c] = n ? sum / n : std::numeric_limits<double>::quiet_NaN();
    }

  std::ostringstream md;
  md << "## Headline: mean over " << categories.size() << " categories (" << selected.size() << " meshes)\n\n| method |";
  for(const char* n : names) md << ' ' << n << " |";
  md << "\n|---|";
  for(int c = 0; c < 9; ++c) md << "---:|";
  md << '\n';
  for(std::size_t k = 0; k < o.methods.size(); ++k) {
    md << "| " << o.methods[k] << " |";
    for(int c = 0; c < 9; ++c) md << ' ' << fmt(headline[k][c], c == 7 ? 1 : 3) << " |";
    md << '\n';
  }
  md << "\n## 1 - Rand index per category\n\n| category |";
  for(const auto& m : o.methods) md << ' ' << m << " |";
  md << "\n|---|";
  for(std::size_t k = 0; k < o.methods.size(); ++k) md << "---:|";
  md << '\n';
  for(const auto& cat : categories) {
    md << "| " << cat << " |";
    for(std::size_t k = 0; k < o.methods.size(); ++k) md << ' ' << fmt(mean_of(table[k][cat], 0)) << " |";
    md << '\n';
  }
  md << "| **mean** |";
  for(std::size_t k = 0; k < o.methods.size(); ++k) md << " **" << fmt(headline[k][0]) << "** |";
  md << '\n';
  for(std::size_t k = 0; k < o.methods.size(); ++k) {
    md << "\n## " << o.methods[k] << "\n\n| category | meshes |";
    for(const char* n : names) md << ' ' << n << " |";
    md << "\n|---|---:|";
    for(int c = 0; c < 9; ++c) md << "---:|";
    md << '\n';
    for(const auto& cat : categories) {
      const Row& r = table[k][cat];
      md << "| " << cat << " | " << r.n << " |";
      for(int c = 0; c < 9; ++c) md << ' ' << fmt(mean_of(r, c), c == 7 ? 1 : 3) << " |";
      md << '\n';
    }
  }
  std::cout << md.str();
  if(!o.markdown.empty()) tools::write_file_atomically(o.markdown, [&](std::ostream& out) { out << md.str(); });
  if(!o.csv.empty())
    tools::write_file_atomically(o.csv, [&](std::ostream& out) {
      out << "method,category,meshes,rand_error,cut_discrepancy,hamming,hamming_rm,hamming_rf,gce,lce,parts,seconds\n";
      for(std::size_t k = 0; k < o.methods.size(); ++k) {
        for(const auto& cat : categories) {
          const Row& r = table[k][cat];
          out << o.methods[k] << ',' << cat << ',' << r.n;
          for(int c = 0; c < 9; ++c) out << ',' << fmt(mean_of(r, c), 6);
          out << '\n';
        }
        out << o.methods[k] << ",mean," << selected.size();
        for(int c = 0; c < 9; ++c) out << ',' << fmt(headline[k][c], 6);
        out << '\n';
      }
    });
  if(!o.per_mesh.empty())
    tools::write_file_atomically(o.per_mesh, [&](std::ostream& out) {
      out << "method,category,model,rand_error,cut_discrepancy,hamming,hamming_rm,hamming_rf,gce,lce,parts,seconds,error\n";
      for(std::size_t k = 0; k < o.methods.size(); ++k)
        for(std::size_t i = 0; i < selected.size(); ++i) {
          const Score& s = scores[i][k];
          out << o.methods[k] << ',' << selected[i].category << ',' << selected[i].id << ',' << fmt(s.s.rand_error, 6)
              << ',' << fmt(s.s.cut_discrepancy, 6) << ',' << fmt(s.s.hamming, 6) << ',' << fmt(s.s.hamming_rm, 6) << ','
              << fmt(s.s.hamming_rf, 6) << ',' << fmt(s.s.gce, 6) << ',' << fmt(s.s.lce, 6) << ',' << fmt(s.parts, 1)
              << ',' << fmt(s.seconds, 4) << ',' << (s.ok ? "" : s.error) << '\n';
        }
    });
}

} // namespace

int main(int argc, char** argv)
{
  Options o;
  try {
    o = parse_options(argc, argv);
  } catch(const std::exception& e) {
    std::cerr << "psb_benchmark: " << e.what() << "\n(see psb_benchmark --help)\n";
    return 2;
  }
  try {
    const std::vector<Model> selected = select_models(o);
    report(o, selected, score_models(o, selected));
  } catch(const std::exception& e) {
    std::cerr << "psb_benchmark: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
