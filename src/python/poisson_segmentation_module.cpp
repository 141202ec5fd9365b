// SPDX-License-Identifier: GPL-3.0-or-later
// The compiled part of the Python package `poisson_segmentation` (`poisson_segmentation._native`):
// NumPy arrays in, NumPy arrays out, the library's named parameters as keyword arguments. The arrays go through the tool's own input pipeline
// (checks, repairs, triangulation, the way back to the input faces), so labels equal the
// tool's on the same mesh.

#include <tools/input_mesh.h>
#include <tools/mesh_readers.h>
#include <tools/parameter_options.h>

#include <CGAL_ext/Poisson_segmentation/colours.h>
#include <CGAL_ext/poisson_segmentation.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;

namespace {

// The library's parameters as Python passes them, by the table's names (`tools/parameter_options.h`);
// unset ones take the library's defaults (for some of them, the strategy's).
struct Parameters
{
  tools::Parameter_values values;
  bool verbose = false;
};

// Vertices (n, 3) of any real type and faces (m, 3) of any integer type, or a sequence of
// index sequences (polygons), as the tool's input mesh.
tools::Input_mesh input_mesh(const py::handle& vertices, const py::handle& faces)
{
  tools::Input_mesh in;
  py::array_t<double, py::array::c_style | py::array::forcecast> v;
  try {
    v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(vertices);
  } catch(const py::error_already_set&) {
  }
  if(!v || v.ndim() != 2 || v.shape(1) != 3)
    throw py::value_error("vertices must be an array of shape (n, 3) of numbers");
  in.points.reserve(static_cast<std::size_t>(v.shape(0)));
  const auto vv = v.unchecked<2>();
  for(py::ssize_t i = 0; i < v.shape(0); ++i) in.points.emplace_back(vv(i, 0), vv(i, 1), vv(i, 2));

  const bool is_array = py::isinstance<py::array>(faces);
  if(is_array && py::reinterpret_borrow<py::array>(faces).ndim() == 2) {
    const auto faces_array = py::reinterpret_borrow<py::array>(faces);
    const char kind = faces_array.dtype().kind();
    if(kind != 'i' && kind != 'u') throw py::value_error("faces must be integers, got dtype " + std::string(py::str(faces_array.dtype())));
    const auto f = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(faces_array);
    const auto ff = f.unchecked<2>();
    for(py::ssize_t i = 0; i < f.shape(0); ++i) {
      std::vector<std::size_t> polygon;
      for(py::ssize_t k = 0; k < f.shape(1); ++k) {
        if(ff(i, k) < 0) throw py::value_error("face " + std::to_string(i) + " has a negative vertex index");
        polygon.push_back(static_cast<std::size_t>(ff(i, k)));
      }
      in.polygons.push_back(std::move(polygon));
    }
  } else if(py::isinstance<py::sequence>(faces) && !py::isinstance<py::str>(faces) && !is_array) {
    for(const py::handle polygon : py::reinterpret_borrow<py::sequence>(faces)) {
      std::vector<std::size_t> indices;
      try {
        for(const long long index : polygon.cast<std::vector<long long>>()) {
          if(index < 0) throw py::value_error("face " + std::to_string(in.polygons.size()) + " has a negative vertex index");
          indices.push_back(static_cast<std::size_t>(index));
        }
      } catch(const py::cast_error&) {
        throw py::value_error("face " + std::to_string(in.polygons.size()) + " is not a sequence of integers");
      }
      in.polygons.push_back(std::move(indices));
    }
  } else
    throw py::value_error("faces must be an integer array of shape (m, k) or a sequence of polygons (sequences of indices)");
  return in;
}

// The checks and repairs of the tool, then the triangulated Surface_mesh. Runs without the GIL.
void build(tools::Input_mesh& in)
{
  std::vector<std::array<std::size_t, 3>> triangles = tools::triangulate_soup(in, "input"); // checks indices, numbers
  const std::string flat = tools::flat_shape(in);
  if(!flat.empty()) throw std::runtime_error("input: " + flat);
  tools::build_mesh(in, triangles, "input");
}

py::dict signature_statistics(const CGAL_ext::Poisson_signature_statistics& s)
{
  py::dict d;
  d["grid_size"] = py::make_tuple(s.grid_size[0], s.grid_size[1], s.grid_size[2]);
  d["voxel_size"] = s.voxel_size;
  d["inside_voxels"] = s.inside_voxels;
  d["solver_iterations"] = s.solver_iterations;
  d["solver_relative_residual"] = s.solver_relative_residual;
  d["max_potential"] = s.max_potential;
  d["max_signature"] = s.max_signature;
  d["holes_closed"] = s.holes_closed;
  d["border_edges"] = s.border_edges;
  d["zero_signature_faces"] = s.zero_signature_faces;
  d["estimated_bytes"] = s.estimated_bytes;
  d["threads"] = s.threads;
  d["seconds_voxelize"] = s.seconds_voxelize;
  d["seconds_solve"] = s.seconds_solve;
  d["seconds_signature"] = s.seconds_signature;
  return d;
}

template <typename T>
py::array_t<T> to_numpy(const std::vector<T>& values)
{
  py::array_t<T> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::object segment(const py::handle& vertices, const py::handle& faces, const Parameters& p, bool return_hierarchy,
                   bool return_statistics)
{
  namespace P = CGAL_ext::parameters;
  tools::Input_mesh in = input_mesh(vertices, faces);
  CGAL_ext::Poisson_segmentation_statistics statistics;
  std::vector<CGAL_ext::Segmented_part> hierarchy;
  std::vector<std::size_t> labels;
  {
    py::gil_scoped_release no_gil; // the computation touches no Python object
    build(in);
    using Face = tools::Mesh::Face_index;
    auto label_map = in.mesh.add_property_map<Face, std::size_t>("f:label", 0).first;
    CGAL_ext::poisson_segmentation(in.mesh, label_map,
                                   tools::named_parameters(p.values) | P::verbose(p.verbose) |
                                       P::segmentation_statistics(&statistics) | P::segmentation_hierarchy(&hierarchy));
    std::vector<std::size_t> triangle_label(in.mesh.number_of_faces());
    for(Face f : in.mesh.faces()) triangle_label[f.idx()] = label_map[f];
    labels = tools::per_input_face_label(in, triangle_label);
  }
  std::vector<std::int64_t> out(labels.begin(), labels.end());
  py::object result = to_numpy(out);
  if(!return_hierarchy && !return_statistics) return result;
  py::list parts;
  if(return_hierarchy) {
    std::vector<std::vector<std::int64_t>> faces_of(hierarchy.size());
    for(std::size_t f = 0; f < labels.size(); ++f)
      if(labels[f] < faces_of.size()) faces_of[labels[f]].push_back(static_cast<std::int64_t>(f));
    for(const CGAL_ext::Segmented_part& part : hierarchy) {
      py::dict d;
      d["label"] = part.label;
      d["parent"] = part.parent;
      d["level"] = part.level;
      d["w_diff"] = part.w_diff;
      d["support"] = part.support;
      d["faces"] = to_numpy(faces_of[part.label]);
      parts.append(d);
    }
  }
  py::dict stats;
  if(return_statistics) {
    stats["signature"] = signature_statistics(statistics.signature);
    stats["components"] = statistics.components;
    stats["parts"] = statistics.parts;
    stats["decomposition_steps"] = statistics.decomposition_steps;
    stats["levels"] = statistics.levels;
    stats["seconds_dual_graph"] = statistics.seconds_dual_graph;
    stats["crease_denoising_steps"] = statistics.crease_denoising_steps;
    stats["seconds_decomposition"] = statistics.seconds_decomposition;
    stats["seconds_refinement"] = statistics.seconds_refinement;
    stats["consensus_grids"] = statistics.consensus_grids;
    stats["consensus_resolution"] = statistics.consensus_resolution;
    stats["consensus_spread"] = statistics.consensus_spread;
    stats["seconds_consensus"] = statistics.seconds_consensus;
    stats["simplified_faces"] = statistics.simplified_faces;
    stats["seconds_simplification"] = statistics.seconds_simplification;
  }
  py::list tuple_items;
  tuple_items.append(result);
  if(return_hierarchy) tuple_items.append(parts);
  if(return_statistics) tuple_items.append(stats);
  return py::tuple(tuple_items);
}

py::object signature(const py::handle& vertices, const py::handle& faces, const Parameters& p, bool return_statistics)
{
  tools::Input_mesh in = input_mesh(vertices, faces);
  CGAL_ext::Poisson_signature_statistics statistics;
  std::vector<double> values;
  {
    py::gil_scoped_release no_gil;
    build(in);
    using Face = tools::Mesh::Face_index;
    auto signature_map = in.mesh.add_property_map<Face, double>("f:signature", 0.0).first;
    CGAL_ext::poisson_shape_signature(in.mesh, signature_map,
                                      tools::named_parameters(p.values) | CGAL_ext::parameters::verbose(p.verbose) |
                                          CGAL_ext::parameters::statistics(&statistics));
    std::vector<double> per_triangle(in.mesh.number_of_faces());
    for(Face f : in.mesh.faces()) per_triangle[f.idx()] = signature_map[f];
    values = tools::per_input_face_mean(in, per_triangle);
  }
  py::object result = to_numpy(values);
  if(!return_statistics) return result;
  return py::make_tuple(result, signature_statistics(statistics));
}

// A mesh file through the tool's checked readers: (vertices (n, 3) float64, faces (m, 3) int64,
// or a list of int64 arrays when not every face is a triangle), as in the file.
py::tuple read_mesh(const std::string& path, double memory_limit)
{
  tools::Input_mesh in;
  {
    py::gil_scoped_release no_gil;
    in = tools::read_input_mesh(path, memory_limit);
  }
  py::array_t<double> v({static_cast<py::ssize_t>(in.points.size()), py::ssize_t(3)});
  auto vv = v.mutable_unchecked<2>();
  for(std::size_t i = 0; i < in.points.size(); ++i)
    for(int k = 0; k < 3; ++k) vv(static_cast<py::ssize_t>(i), k) = in.points[i][k];
  bool triangles = true;
  for(const auto& polygon : in.polygons) triangles = triangles && polygon.size() == 3;
  if(triangles) {
    py::array_t<std::int64_t> f({static_cast<py::ssize_t>(in.polygons.size()), py::ssize_t(3)});
    auto ff = f.mutable_unchecked<2>();
    for(std::size_t i = 0; i < in.polygons.size(); ++i)
      for(int k = 0; k < 3; ++k) ff(static_cast<py::ssize_t>(i), k) = static_cast<std::int64_t>(in.polygons[i][k]);
    return py::make_tuple(v, f);
  }
  py::list faces;
  for(const auto& polygon : in.polygons) faces.append(to_numpy(std::vector<std::int64_t>(polygon.begin(), polygon.end())));
  return py::make_tuple(v, faces);
}

// The keyword arguments of both calls: the table's parameters that Python offers (of the
// signature's alone for signature()), by their names, and verbose.
Parameters parameters_from(const py::kwargs& kwargs, bool segmentation)
{
  Parameters p;
  for(const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    const py::handle value = item.second;
    const auto wrong_type = [&]() {
      return py::type_error(key + " got a value of the wrong type: " + std::string(py::repr(value)));
    };
    if(key == "verbose") {
      try {
        p.verbose = value.cast<bool>();
      } catch(const py::cast_error&) {
        throw wrong_type();
      }
      continue;
    }
    const tools::Parameter_option* row = tools::find_parameter_option(key);
    if(row == nullptr || !(row->front_ends & tools::PYTHON) || !(segmentation || row->signature))
      throw py::type_error("unexpected keyword argument '" + key + "'");
    std::visit(
        [&](auto field) {
          using T = typename std::decay_t<decltype(p.values.*field)>::value_type;
          if(value.is_none()) {
            (p.values.*field).reset();
            return;
          }
          if constexpr(std::is_enum_v<T>) {
            if(!py::isinstance<py::str>(value)) throw wrong_type();
            const std::string name = value.cast<std::string>();
            const int choice = tools::choice_value(*row, name);
            if(choice < 0) throw py::value_error(key + " takes " + tools::spellings(*row, true) + ", got '" + name + "'");
            p.values.*field = static_cast<T>(choice);
          } else {
            try {
              p.values.*field = value.cast<T>();
            } catch(const py::cast_error&) {
              throw wrong_type();
            }
          }
        },
        row->field);
  }
  return p;
}

} // namespace

PYBIND11_MODULE(_native, m)
{
  m.doc() = "3D mesh segmentation by the Poisson equation (Pan, Chen and Liu 2009), from the CGAL_ext package.";
  // The library's documented errors, and the readers' and repairs', as ValueError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if(p) std::rethrow_exception(p);
    } catch(const py::builtin_exception&) {
      throw; // ValueError, TypeError raised here on purpose: pybind11 translates them
    } catch(const CGAL_ext::Invalid_input_error& e) {
      // The keyword that changes the outcome, by the table (the library names its parameter).
      const tools::Parameter_option* row = tools::find_parameter_option(e.parameter());
      const std::string keyword = row != nullptr && (row->front_ends & tools::PYTHON) ? " [keyword " + row->parameter + "]" : "";
      PyErr_SetString(PyExc_ValueError, (e.what() + keyword).c_str());
    } catch(const std::runtime_error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.def(
      "segment",
      [](const py::handle& vertices, const py::handle& faces, bool return_hierarchy, bool return_statistics,
         const py::kwargs& kwargs) {
        return segment(vertices, faces, parameters_from(kwargs, true), return_hierarchy, return_statistics);
      },
      py::arg("vertices"), py::arg("faces"), py::kw_only(), py::arg("return_hierarchy") = false,
      py::arg("return_statistics") = false,
      "segment(vertices, faces, *, return_hierarchy=False, return_statistics=False, **parameters)\n\n"
      "Labels, one per face (int64, 0 is the main part of the largest component). vertices: (n, 3)\n"
      "numbers; faces: (m, 3) integers, or a sequence of polygons (triangulated inside, labels stay\n"
      "per face). parameters: the library's named parameters with its defaults (voxel_resolution=64,\n"
      "voxelizer='aabb'|'zbuffer'|'side-of-mesh', poisson_solver='multigrid'|'cg'|'cholesky',\n"
      "solver_tolerance, signature_ring, principal_frame, interpolated_signature, surface_boundary, close_holes,\n"
      "memory_limit (bytes), threads (0: every core), segmentation_method='recursive-poisson'|'gorelick',\n"
      "decomposition_strategy='all-branches'|'paper' ('_' for '-' too), exit_threshold, max_depth, consensus_grids, part_exit_threshold,\n"
      "core_region_slack, cut_window, concave_cut_share, min_part_size, refine_boundaries, refinement_band, verbose; None: the\n"
      "strategy's default). With return_hierarchy, also a list of parts {label, parent, level,\n"
      "w_diff, support, faces}; with return_statistics, a dict of the statistics. Raises ValueError on bad\n"
      "input with the library's message.");
  m.def(
      "signature",
      [](const py::handle& vertices, const py::handle& faces, bool return_statistics, const py::kwargs& kwargs) {
        return signature(vertices, faces, parameters_from(kwargs, false), return_statistics);
      },
      py::arg("vertices"), py::arg("faces"), py::kw_only(), py::arg("return_statistics") = false,
      "signature(vertices, faces, *, return_statistics=False, **parameters)\n\n"
      "The Poisson signature of each face (float64), in mesh units squared; the signature's\n"
      "parameters as in segment().");
  m.def("read", &read_mesh, py::arg("path"), py::kw_only(), py::arg("memory_limit") = 0.0,
        "read(path, *, memory_limit=0) -> (vertices, faces)\n\n"
        "A mesh file (OFF, OBJ, PLY, STL, each also .gz) through the tool's checked readers:\n"
        "vertices (n, 3) float64, faces (m, 3) int64, or a list of int64 arrays when some face is\n"
        "not a triangle. Raises ValueError with the reason on a bad file, and on one whose bytes\n"
        "(decompressed) would pass memory_limit bytes (0: 3/4 of the physical memory).");
  m.def(
      "defaults",
      []() {
        namespace D = CGAL_ext::defaults;
        const CGAL_ext::Decomposition_strategy all = CGAL_ext::Decomposition_strategy::ALL_BRANCHES;
        py::dict d;
        d["voxel_resolution"] = D::voxel_resolution;
        d["exit_threshold"] = D::exit_threshold_for(all);
        d["max_depth"] = D::max_depth_for(all);
        d["consensus_grids"] = D::consensus_grids_for(all);
        d["threads"] = D::threads;
        d["refine_boundaries"] = D::refine_boundaries;
        return d;
      },
      "defaults() -> dict\n\n"
      "The library's defaults of segment()'s main parameters (voxel_resolution, exit_threshold,\n"
      "max_depth, consensus_grids, threads, refine_boundaries), for front ends that show them.");
  m.def(
      "part_colour", [](std::size_t label) { return CGAL_ext::label_colour(label); }, py::arg("label"),
      "part_colour(label) -> (r, g, b)\n\n"
      "The colour the tool draws part `label` in (0-255 each), as its PLY output has it.");
  m.attr("__version__") = CGAL_EXT_VERSION_STRING;
}
