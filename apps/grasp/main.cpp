// grasp: the command-line program of GRASP (docs/cli.md).
//
//   grasp info FILE
//   grasp contacts FILE [--json OUT|-] [--tolerance L] [--threads N] [--quiet]
//   grasp plan FILE [--method M] [--motions translations|hybrid|rigid] [--connected|--no-connected]
//                   [--graph full|one] [--path-planner off|ask|answers=FILE] [--tolerance L]
//                   [--json OUT|-] [--dot OUT] [--allow-interference] [--threads N] [--quiet]
//   grasp render FILE --png OUT [--step K] [--view V] [--size WxH] [plan options]
//
// Exit status: 0 success; 2 bad input or usage, with one line "grasp: error: ..." on standard
// error; 3 a model refused as invalid because parts interpenetrate (the same one line); 1 an
// internal error (a bug: it must not happen). Only this file decides exit statuses
// and prints errors; the commands (commands.h) return results or throw.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "commands.h"
#include "console.h"
#include "grasp/model/error.h"

#ifndef GRASP_VERSION
#define GRASP_VERSION "unknown"
#endif

namespace {

constexpr int kExitInternal = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInterference = 3;

int fail(int status, const std::string& kind, const std::string& message) {
  std::cout.flush();
  std::fprintf(stderr, "grasp: %s: %s\n", kind.c_str(), grasp::cli::one_line(message).c_str());
  std::fflush(stderr);
  return status;
}

// The command named on the command line ("" before one is parsed), for pointing at its --help.
std::string selected_command(const CLI::App& app) {
  const auto selected = app.get_subcommands();
  return selected.empty() ? std::string() : selected.front()->get_name();
}

int run(int argc, char** argv) {
  CLI::App app(
      "GRASP: geometric assembly sequence planning from CAD geometry "
      "(after R. H. Wilson, On Geometric Assembly Planning, 1992)",
      "grasp");
  app.set_version_flag("--version", std::string("grasp ") + GRASP_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  grasp::cli::InfoArgs info;
  grasp::cli::ContactsArgs contacts;
  grasp::cli::add_info_command(app, info);
  grasp::cli::add_contacts_command(app, contacts);
  grasp::cli::PlanArgs plan;
  grasp::cli::add_plan_command(app, plan);
  grasp::cli::RenderArgs render;
  grasp::cli::add_render_command(app, render);
  grasp::cli::SequencesArgs sequences;
  grasp::cli::add_sequences_command(app, sequences);
  grasp::cli::DirectionsArgs directions;
  grasp::cli::add_directions_command(app, directions);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string cmd = selected_command(app);
    // CLI11 says "A subcommand is required" for a misspelt command; name it instead.
    if (cmd.empty() && argc > 1 && argv[1][0] != '-') {
      std::string known;
      for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
        known += (known.empty() ? "" : ", ") + sub->get_name();
      }
      return fail(kExitBadInput, "error",
                  "unknown command '" + std::string(argv[1]) + "' (expected one of " + known +
                      "; see 'grasp --help')");
    }
    return fail(
        kExitBadInput, "error",
        std::string(e.what()) + " (see 'grasp " + (cmd.empty() ? "" : cmd + " ") + "--help')");
  }

  const std::string cmd = selected_command(app);
  std::string command_line = "grasp";
  for (int i = 1; i < argc; ++i) command_line += std::string(" ") + argv[i];
  info.input.command_line = contacts.input.command_line = plan.input.command_line =
      render.plan.input.command_line = directions.input.command_line = command_line;
  try {
    if (cmd == "info") grasp::cli::apply_run_limits(info.input);
    if (cmd == "contacts") grasp::cli::apply_run_limits(contacts.input);
    if (cmd == "plan") grasp::cli::apply_run_limits(plan.input);
    if (cmd == "render") grasp::cli::apply_run_limits(render.plan.input);
    if (cmd == "directions") grasp::cli::apply_run_limits(directions.input);
    if (cmd == "info") {
      const grasp::cli::Console console(info.input.quiet);
      return grasp::cli::run_info(info, console);
    }
    if (cmd == "contacts") {
      const grasp::cli::Console console(contacts.input.quiet);
      return grasp::cli::run_contacts(contacts, console);
    }
    if (cmd == "plan") {
      const grasp::cli::Console console(plan.input.quiet);
      return grasp::cli::run_plan(plan, console);
    }
    if (cmd == "sequences") {
      const grasp::cli::Console console(sequences.quiet);
      return grasp::cli::run_sequences(sequences, console);
    }
    if (cmd == "directions") {
      const grasp::cli::Console console(directions.input.quiet);
      return grasp::cli::run_directions(directions, console);
    }
    if (cmd == "render") {
      const grasp::cli::Console console(render.plan.input.quiet);
      return grasp::cli::run_render(render, console);
    }
  } catch (const grasp::cli::UsageError& e) {
    return fail(kExitBadInput, "error",
                std::string(e.what()) + " (see 'grasp " + cmd + " --help')");
  }
  return fail(kExitInternal, "internal error", "no handler for command '" + cmd + "'");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const grasp::Error& e) {
    const bool refused = e.kind() == grasp::ErrorKind::interference;
    return fail(refused ? kExitInterference : kExitBadInput, "error", e.what());
  } catch (const std::bad_alloc&) {
    if (grasp::cli::memory_limited())
      return fail(kExitBadInput, "error", "the run needs more memory than --max-memory allows");
    return fail(kExitInternal, "internal error", "out of memory");
  } catch (const std::exception& e) {
    return fail(kExitInternal, "internal error", e.what());
  } catch (...) {
    return fail(kExitInternal, "internal error", "unknown exception");
  }
}
