// SPDX-License-Identifier: GPL-3.0-or-later

#include "command_line.h"

#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <utility>

namespace tools {
namespace {

// CLI11 writes the description before its own usage line; the tools' usage comes first.
class Usage_first_formatter : public CLI::Formatter
{
public:
  explicit Usage_first_formatter(std::string usage) : m_usage(std::move(usage)) { column_width(24); }

  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override
  {
    if(mode == CLI::AppFormatMode::Sub) return CLI::Formatter::make_help(app, name, mode);
    std::ostringstream out;
    out << m_usage << "\n\n" << app->get_description() << "\n" << make_positionals(app) << make_groups(app, mode)
        << "\n" << make_footer(app);
    return out.str();
  }

private:
  std::string m_usage;
};

} // namespace

void prepare_command_line(CLI::App& app, const std::string& usage)
{
  app.formatter(std::make_shared<Usage_first_formatter>(usage));
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.set_help_flag("-h,--help", "print this help");
}

void add_parameter_options(CLI::App& app, Parameter_values& values, Front_end front_end, const std::string& group,
                           const std::string& heading)
{
  for(const Parameter_option& row : parameter_options()) {
    if(!(row.front_ends & front_end) || row.flag.empty() || row.group != group) continue;
    const Parameter_option* r = &row;
    CLI::Option* option =
        row.value_name.empty()
            ? app.add_flag_callback(row.flag, [&values, r] { set_from_text(values, *r, "", r->flag); }, row.help)
            : app.add_option_function<std::string>(
                     row.flag, [&values, r](const std::string& text) { set_from_text(values, *r, text, r->flag); },
                     row.help)
                  ->type_name(row.value_name);
    option->group(heading);
  }
}

void parse_command_line(CLI::App& app, int argc, char** argv)
{
  try {
    app.parse(argc, argv);
  } catch(const CLI::CallForHelp&) {
    std::cout << app.help();
    std::exit(0);
  } catch(const CLI::ExtrasError&) {
    // The first argument nothing took: an option no one knows (positionals take the rest).
    for(const std::string& extra : app.remaining())
      if(!extra.empty() && extra[0] == '-') throw Option_error("unknown option " + extra);
    throw Option_error("unexpected argument " + (app.remaining().empty() ? std::string() : app.remaining().front()));
  } catch(const CLI::ParseError& e) {
    throw Option_error(e.what());
  }
}

} // namespace tools
