// SPDX-License-Identifier: GPL-3.0-or-later
// The command lines of the tools on CLI11, the library's parameters added from the one table
// (`parameter_options.h`), and parse errors as one exception with CLI11's message.

#ifndef CGAL_EXT_TOOLS_COMMAND_LINE_H
#define CGAL_EXT_TOOLS_COMMAND_LINE_H

#include <tools/parameter_options.h>

#include <CLI/CLI.hpp>

#include <string>

namespace tools {

/// Sets up `app` as the tools' command lines are: the usage lines first, then the description,
/// the options by group and the footer; `-h, --help`; an option given twice takes its last value.
void prepare_command_line(CLI::App& app, const std::string& usage);

/// Adds to `app` the table's parameters of help group `group` that `front_end` offers, under
/// the help heading `heading`; each sets its field of `values` (range-checked).
void add_parameter_options(CLI::App& app, Parameter_values& values, Front_end front_end, const std::string& group,
                           const std::string& heading);

/// Parses the command line with `app`. `--help` prints the help and exits 0; a bad command line
/// throws `Option_error` (an unknown option as "unknown option --x").
void parse_command_line(CLI::App& app, int argc, char** argv);

} // namespace tools

#endif // CGAL_EXT_TOOLS_COMMAND_LINE_H
