// SPDX-License-Identifier: GPL-3.0-or-later

#include "options.h"

#include <tools/command_line.h>

#include <set>
#include <sstream>
#include <string>
#include <type_traits>

namespace poisson_segment {
namespace {

const char* const description =
    "Segments MESH (OFF, OBJ, PLY or STL, each also gzip-compressed as .gz; non-triangle faces\n"
    "are triangulated, outputs stay per input face) into parts by the Poisson equation (Pan, Chen\n"
    "and Liu 2009). Without MESH, a generated torso with five limbs is used.";

const char* const footer =
    "Batch mode (several meshes or a folder, with --output-dir): each mesh runs in a process of its\n"
    "own, so one that crashes or hangs is reported and the batch goes on. Progress (mesh i of n,\n"
    "time left) goes to stderr. SIGINT or SIGTERM stops the meshes in flight (no partial files),\n"
    "writes the summary and exits 128 + the signal.\n"
    "\n"
    "exit status: 0 success, 1 unreadable or invalid mesh or output (in batch mode: any mesh\n"
    "failed), 2 usage error, 128 + N stopped by signal N (batch mode)";

const std::set<std::string> output_formats = {"seg", "ply", "signature", "hierarchy", "obj", "parts"};

// The tool's own options with a value, range-checked as the table's are.
template <typename Number>
void add_number(CLI::App& app, const std::string& flag, Number& target, double lo, double hi, bool open,
                const std::string& value_name, const std::string& help, const std::string& group)
{
  app.add_option_function<std::string>(
         flag,
         [&target, flag, lo, hi, open](const std::string& text) {
           target = static_cast<Number>(
               tools::number_from_text(text, std::is_integral_v<Number>, lo, hi, open, open, flag));
         },
         help)
      ->type_name(value_name)
      ->group(group);
}

// The segmentation's options: --method, the library's, and the outputs of the labels.
void add_segmentation_options(CLI::App& app, Options& o)
{
  tools::Parameter_values& v = o.parameters;
  const std::string segmentation = "segmentation";
  app.add_option_function<std::string>(
         "--method",
         [&o](const std::string& m) {
           if(m != "poisson" && m != "gorelick" && m != "sdf")
             throw tools::Option_error("--method takes poisson, gorelick or sdf, got '" + m + "'");
           o.method = m;
         },
         "the paper's recursive decomposition (default), Gorelick's 60%\nbaseline, or CGAL's "
         "segmentation_via_sdf_values at CGAL's defaults")
      ->type_name("poisson|gorelick|sdf")
      ->group(segmentation);
  tools::add_parameter_options(app, v, tools::TOOL, "segmentation", segmentation);
  app.add_option("--hierarchy", o.hierarchy_file,
                 "write the parts' hierarchy as JSON: per label its parent, level,\nw_diff, support (how many "
                 "--grids make the part) and input faces")
      ->type_name("FILE")
      ->group(segmentation);
  app.add_option("--seg", o.seg_file, "write one 0-based label per line, in the input's face order")
      ->type_name("FILE")
      ->group(segmentation);

}

// The signature's options and the mesh outputs.
void add_signature_options(CLI::App& app, Options& o)
{
  tools::Parameter_values& v = o.parameters;
  const std::string signature = "signature";
  tools::add_parameter_options(app, v, tools::TOOL, "signature", signature);
  app.add_option("--signature", o.signature_file, "write one signature value per line, in the input's face order")
      ->type_name("FILE")
      ->group(signature);
  app.add_option("--ply", o.ply_file,
                 "write the mesh with a colour per part (per signature with --signature-only),\nthe label as the "
                 "int face property part and the signature as the float\nface property quality (MeshLab's face "
                 "quality)")
      ->type_name("FILE")
      ->group(signature);
  app.add_option("--obj", o.obj_file, "write the mesh as OBJ with a group per part (g part_L), faces in input order")
      ->type_name("FILE")
      ->group(signature);
  app.add_option("--parts-dir", o.parts_dir, "write each part as its own mesh, DIR/part_L.off")
      ->type_name("DIR")
      ->group(signature);
  app.add_flag("--signature-only", o.signature_only, "compute the signature only, no segmentation")->group(signature);

}

// The input's options, the research switches and the reports.
void add_input_options(CLI::App& app, Options& o)
{
  tools::Parameter_values& v = o.parameters;
  tools::add_parameter_options(app, v, tools::TOOL, "experimental",
                               "experimental (research switches; each default is measured in doc/measurements.md)");


  const std::string input = "input";
  tools::add_parameter_options(app, v, tools::TOOL, "input", input);
  app.add_flag("--check", o.check, "also count self-intersecting face pairs (PMP::self_intersections)")->group(input);
  app.add_flag("--json", o.json, "print one JSON object with counts and stage times on stdout")->group(input);
  app.add_flag("--verbose", o.verbose, "report each stage on stderr with its time and key numbers")->group(input);

}

// Batch mode's options.
void add_batch_options(CLI::App& app, Options& o)
{
  const std::string batch = "several meshes (batch mode)";
  app.add_option("--output-dir", o.output_dir, "write DIR/<name>.seg (and the --formats asked for) per mesh")
      ->type_name("DIR")
      ->group(batch);
  app.add_option_function<std::string>(
         "--formats",
         [&o](const std::string& list) {
           o.formats.clear();
           std::stringstream items(list);
           for(std::string f; std::getline(items, f, ',');) {
             if(!output_formats.count(f))
               throw tools::Option_error(
                   "--formats takes a comma-separated list of seg, ply, signature, hierarchy, obj, parts, got '" + f +
                   "'");
             o.formats.insert(f);
           }
         },
         "comma-separated from seg, ply, signature (.sig), hierarchy\n(.hierarchy.json), obj, parts "
         "(<name>.parts/part_L.off) (default seg)")
      ->type_name("LIST")
      ->group(batch);
  add_number(app, "--jobs", o.jobs, 1, 1024, false, "N", "meshes segmented at once (default 1)", batch);
  add_number(app, "--timeout", o.timeout, 0, 1e9, true, "SECONDS",
             "stop a mesh that takes longer (status \"timeout\", no outputs)", batch);
  app.add_option("--summary", o.summary_file,
                 "one JSON object per mesh and line (default DIR/summary.jsonl), with\n\"status\": \"ok\", "
                 "\"error\", \"crashed\" (and \"signal\"), \"timeout\" or\n\"interrupted\", and the reason; --json "
                 "prints them too")
      ->type_name("FILE")
      ->group(batch);
  app.add_flag("--resume", o.resume,
               "skip the meshes that the summary says are \"ok\" and whose outputs\nare all there (after an "
               "interrupted or killed batch)")
      ->group(batch);
}

} // namespace

Options parse(int argc, char** argv)
{
  Options o;
  tools::Parameter_values& v = o.parameters;
  CLI::App app(description, "poisson_segment");
  tools::prepare_command_line(app, "usage: poisson_segment [options] [MESH]\n"
                                   "       poisson_segment [options] --output-dir DIR MESH|FOLDER...");
  app.footer(footer);

  add_segmentation_options(app, o);
  add_signature_options(app, o);
  add_input_options(app, o);
  add_batch_options(app, o);
  app.add_option("MESH", o.inputs, "a mesh, or in batch mode meshes and folders")->type_name("");

  try {
    tools::parse_command_line(app, argc, argv);
  } catch(const tools::Option_error& e) {
    throw Usage_error(e.what());
  }
  if(o.method == "gorelick") v.segmentation_method = CGAL_ext::Segmentation_method::GORELICK;
  // One folder alone is batch mode only with --output-dir (else it is refused as not a mesh).
  o.batch = o.inputs.size() > 1 || !o.output_dir.empty();
  if(o.batch) {
    if(o.output_dir.empty()) throw Usage_error("several meshes or a folder need --output-dir");
    if(!o.seg_file.empty() || !o.ply_file.empty() || !o.signature_file.empty() || !o.hierarchy_file.empty() ||
       !o.obj_file.empty() || !o.parts_dir.empty())
      throw Usage_error("--seg, --ply, --signature, --hierarchy, --obj and --parts-dir name one mesh's outputs; with several meshes use --output-dir and --formats");
    if(o.inputs.empty()) throw Usage_error("--output-dir needs meshes or folders to read");
  } else {
    if(o.jobs != 1 || !o.summary_file.empty() || o.timeout > 0 || o.resume)
      throw Usage_error("--jobs, --summary, --timeout and --resume are for several meshes (with --output-dir)");
    if(!o.inputs.empty()) o.mesh = o.inputs[0];
  }
  return o;
}

} // namespace poisson_segment
