#include "command_line.h"

#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "coefficients_request.h"
#include "fit_service.h"
#include "flutter_request.h"
#include "forced_response_request.h"
#include "forces_request.h"
#include "job_request.h"
#include "request_document.h"
#include "serve_command.h"
#include "service_limits.h"
#include "stability_request.h"
#include "store.h"
#include "sweep_command.h"

namespace indicial::service {
namespace {

struct CommandOptions {
  std::optional<std::string> input;  // --input FILE (stdin otherwise)
  std::optional<std::string> db;     // --db PATH
};

// A command that answers one request document; it reads the document as the HTTP route
// `route` does (the same schema, then the same operation), so both list the same violations.
struct DocumentCommand {
  std::string route;
  std::function<nlohmann::json(const nlohmann::json&, const CommandOptions&)> answer;
};

// The store of --db, opened once per process.
Store* store_of(const CommandOptions& options) {
  static std::unique_ptr<Store> store;
  if (!options.db) return nullptr;
  if (!store) store = Store::open(*options.db);
  return store.get();
}

// The published schemas, the same as `indicial serve` validates against.
const SchemaValidator& schemas() { return SchemaValidator::published(); }

const std::map<std::string, DocumentCommand>& document_commands() {
  static const std::map<std::string, DocumentCommand> commands = {
      {"coefficients",
       {"/v1/coefficients",
        [](const nlohmann::json& body, const CommandOptions&) {
          return coefficients_document(body, Limits::from_environment());
        }}},
      {"fit",
       {"/v1/fits",
        [](const nlohmann::json& body, const CommandOptions& options) {
          return fit_document(body, Limits::from_environment(), store_of(options)).document;
        }}},
      {"march",
       {"/v1/jobs",
        [](const nlohmann::json& body, const CommandOptions& options) {
          const Limits limits = Limits::from_environment();
          check_job_request(body, limits, store_of(options));
          return job_result_document(body, limits, store_of(options), nullptr).value();
        }}},
      {"stability",
       {"/v1/stability",
        [](const nlohmann::json& body, const CommandOptions& options) {
          return stability_document(body, Limits::from_environment(), store_of(options));
        }}},
      {"flutter",
       {"/v1/flutter",
        [](const nlohmann::json& body, const CommandOptions& options) {
          return flutter_document(body, Limits::from_environment(), store_of(options));
        }}},
      {"forced-response",
       {"/v1/forced-response",
        [](const nlohmann::json& body, const CommandOptions& options) {
          return forced_response_document(body, Limits::from_environment(), store_of(options));
        }}},
      {"forces",
       {"/v1/forces",
        [](const nlohmann::json& body, const CommandOptions& options) {
          return forces_document(body, Limits::from_environment(), store_of(options));
        }}},
  };
  return commands;
}

void print_usage(std::ostream& out) {
  out << "usage: indicial serve [--host H] [--port P] [--db PATH] [--threads N] [--workers N]\n"
         "                      [--tokens FILE [--metrics-auth] [--queued-jobs-per-token N]\n"
         "                       [--computations-per-token N]] [--cors-origin ORIGIN]...\n"
         "                      [--tls-cert FILE --tls-key FILE]\n"
         "       indicial healthcheck [--url URL]\n"
         "       indicial sweep [plan|run|merge] ... (indicial sweep --help)\n"
         "       indicial <command> [--input FILE] [--db PATH]\n"
         "commands (request JSON on stdin or --input, response JSON on stdout):\n";
  for (const auto& [name, unused] : document_commands()) out << "  " << name << "\n";
}

std::string read_all(std::istream& in) {
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string read_input(const CommandOptions& options) {
  if (!options.input) return read_all(std::cin);
  std::ifstream file(*options.input, std::ios::binary);
  if (!file) throw RequestError(400, "Unreadable input", {{"", "cannot open " + *options.input}});
  return read_all(file);
}

std::optional<CommandOptions> parse_options(const std::vector<std::string>& arguments) {
  CommandOptions options;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& flag = arguments[i];
    if ((flag == "--input" || flag == "--db") && i + 1 < arguments.size()) {
      (flag == "--input" ? options.input : options.db) = arguments[++i];
    } else {
      std::cerr << "indicial: unknown or incomplete option '" << flag << "'\n";
      return std::nullopt;
    }
  }
  return options;
}

}  // namespace

int run_command_line(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "help") {
    print_usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  if (name == "serve") return run_serve(std::vector<std::string>(argv + 2, argv + argc));
  if (name == "sweep") return run_sweep_command(std::vector<std::string>(argv + 2, argv + argc));
  if (name == "healthcheck")
    return run_healthcheck(std::vector<std::string>(argv + 2, argv + argc));
  const auto command = document_commands().find(name);
  if (command == document_commands().end()) {
    std::cerr << "indicial: unknown command '" << name << "'\n";
    print_usage(std::cerr);
    return 2;
  }
  const auto options = parse_options(std::vector<std::string>(argv + 2, argv + argc));
  if (!options) return 2;
  try {
    const DocumentCommand& document_command = command->second;
    const nlohmann::json response = document_command.answer(
        read_request_document(read_input(*options), schemas(), document_command.route), *options);
    std::cout << response.dump() << "\n";
    return 0;
  } catch (const RequestError& error) {
    for (const FieldError& field : error.errors()) {
      std::cerr << "indicial: " << (field.pointer.empty() ? "(body)" : field.pointer) << ": "
                << field.message << "\n";
    }
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "indicial: " << error.what() << "\n";
    return 1;
  }
}

}  // namespace indicial::service
