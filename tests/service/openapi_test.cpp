#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "schema_validator.h"

using indicial::service::SchemaValidator;
using nlohmann::json;

namespace {

const json& openapi() {
  static const json document = [] {
    std::ifstream in(std::filesystem::path(INDICIAL_SOURCE_DIR) / "schemas" / "openapi.json");
    return json::parse(in);
  }();
  return document;
}

const std::vector<std::string> kMethods = {"get", "put", "post", "delete", "patch"};

// Calls visit(operation, method, path) for every operation of the document.
void for_each_operation(
    const std::function<void(const json&, const std::string&, const std::string&)>& visit) {
  for (const auto& [path, item] : openapi()["paths"].items()) {
    for (const std::string& method : kMethods) {
      if (item.contains(method)) visit(item[method], method, path);
    }
  }
}

// Calls visit(node, pointer) for every object in the subtree.
void for_each_object(const json& node, const std::string& pointer,
                     const std::function<void(const json&, const std::string&)>& visit) {
  if (node.is_object()) {
    visit(node, pointer);
    for (const auto& [key, child] : node.items())
      for_each_object(child, pointer + "/" + key, visit);
  } else if (node.is_array()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      for_each_object(node[i], pointer + "/" + std::to_string(i), visit);
    }
  }
}

// Follows a components $ref (responses, headers, parameters) to its target.
const json& dereference(const json& node) {
  if (!node.contains("$ref")) return node;
  return openapi().at(json::json_pointer(node["$ref"].get<std::string>().substr(1)));
}

const json& operation(const std::string& method, const std::string& path) {
  return openapi().at("paths").at(path).at(method);
}

const json& response(const std::string& method, const std::string& path,
                     const std::string& status) {
  return dereference(operation(method, path).at("responses").at(status));
}

bool has_header(const json& resolved_response, const std::string& header) {
  return resolved_response.contains("headers") && resolved_response["headers"].contains(header);
}

}  // namespace

TEST_CASE("the OpenAPI document is JSON of version 3.1", "[schema]") {
  CHECK(openapi()["openapi"] == "3.1.0");
  CHECK(openapi()["info"].contains("version"));
  CHECK(openapi()["components"]["schemas"].size() > 40);
}

TEST_CASE("every $ref of the OpenAPI document resolves", "[schema]") {
  int refs = 0;
  for_each_object(openapi(), "", [&](const json& node, const std::string& pointer) {
    if (!node.contains("$ref") || !node["$ref"].is_string()) return;
    const std::string target = node["$ref"];
    INFO(pointer << " -> " << target);
    REQUIRE(target.rfind("#/components/", 0) == 0);
    CHECK(openapi().contains(json::json_pointer(target.substr(1))));
    ++refs;
  });
  CHECK(refs > 100);
}

TEST_CASE("every route of the contract is in the OpenAPI document", "[schema]") {
  const std::vector<std::pair<std::string, std::string>> routes = {
      {"post", "/v1/coefficients"},
      {"post", "/v1/fits"},
      {"get", "/v1/fits"},
      {"get", "/v1/fits/{id}"},
      {"get", "/v1/fits/{id}/plot.svg"},
      {"post", "/v1/jobs"},
      {"get", "/v1/jobs"},
      {"get", "/v1/jobs/{id}"},
      {"delete", "/v1/jobs/{id}"},
      {"get", "/v1/jobs/{id}/result"},
      {"get", "/v1/jobs/{id}/plot.svg"},
      {"post", "/v1/sweeps"},
      {"get", "/v1/sweeps"},
      {"get", "/v1/sweeps/{id}"},
      {"delete", "/v1/sweeps/{id}"},
      {"get", "/v1/sweeps/{id}/result"},
      {"post", "/v1/stability"},
      {"post", "/v1/flutter"},
      {"post", "/v1/forced-response"},
      {"post", "/v1/forces"},
      {"get", "/v1/health"},
      {"get", "/v1/limits"},
      {"get", "/v1/openapi.json"},
      {"get", "/metrics"},
      {"get", "/"},
      {"get", "/v1/jobs/{id}/report.html"},
      {"get", "/v1/fits/{id}/report.html"}};
  for (const auto& [method, path] : routes) {
    INFO(method << " " << path);
    CHECK(openapi()["paths"].contains(path));
    CHECK(openapi()["paths"][path].contains(method));
  }
}

TEST_CASE("every operation has a unique operationId and described responses", "[schema]") {
  std::set<std::string> ids;
  for_each_operation([&](const json& op, const std::string& method, const std::string& path) {
    INFO(method << " " << path);
    REQUIRE(op.contains("operationId"));
    CHECK(ids.insert(op["operationId"].get<std::string>()).second);
    REQUIRE(op.contains("responses"));
    CHECK_FALSE(op["responses"].empty());
    for (const auto& [status, r] : op["responses"].items()) {
      INFO("status " << status);
      CHECK(dereference(r).contains("description"));
    }
  });
  CHECK(ids.size() == 27);
}

TEST_CASE("every JSON body of an operation is a named schema the validator knows", "[schema]") {
  const SchemaValidator& validator = SchemaValidator::published();
  const auto check_content = [&](const json& content) {
    for (const std::string type : {"application/json", "application/problem+json"}) {
      if (!content.contains(type)) continue;
      const json& schema = content[type]["schema"];
      if (!schema.contains("$ref")) continue;  // the OpenAPI document itself: any object
      const std::string name = schema["$ref"].get<std::string>().substr(21);
      INFO(name);
      CHECK(validator.has_schema(name));
    }
  };
  for_each_operation([&](const json& op, const std::string&, const std::string&) {
    if (op.contains("requestBody")) check_content(op["requestBody"]["content"]);
    for (const auto& [status, r] : op["responses"].items()) {
      if (dereference(r).contains("content")) check_content(dereference(r)["content"]);
    }
  });
  for (const std::string& name : validator.schema_names()) CHECK(validator.has_schema(name));
}

TEST_CASE("errors are problem documents and every body-taking route declares them", "[schema]") {
  for_each_operation([&](const json& op, const std::string& method, const std::string& path) {
    INFO(method << " " << path);
    for (const auto& [status, r] : op["responses"].items()) {
      if (status[0] != '4') continue;
      INFO("status " << status);
      CHECK(dereference(r)["content"]["application/problem+json"]["schema"]["$ref"] ==
            "#/components/schemas/Problem");
    }
    if (method != "post") return;
    for (const std::string status : {"400", "413", "415", "422"}) {
      INFO("status " << status);
      CHECK(op["responses"].contains(status));
    }
  });
  CHECK(has_header(response("post", "/v1/jobs", "429"), "Retry-After"));
}

TEST_CASE("API tokens are an optional bearer scheme, 401 and 403 are declared", "[schema]") {
  CHECK(openapi()["components"]["securitySchemes"]["bearerToken"]["scheme"] == "bearer");
  CHECK(openapi()["security"] == json::parse(R"([{}, {"bearerToken": []}])"));
  for_each_operation([&](const json& op, const std::string& method, const std::string& path) {
    INFO(method << " " << path);
    // Every route but health needs a token; read is the lowest role, so only writes and
    // restricted metrics can be refused for the role (403).
    const bool open = path == "/v1/health";
    const bool ranked = method != "get" || path == "/metrics";
    CHECK(op["responses"].contains("401") != open);
    CHECK(op["responses"].contains("403") == ranked);
  });
  CHECK(has_header(response("get", "/v1/jobs", "401"), "WWW-Authenticate"));
}

TEST_CASE("created resources carry Location, fits X-Cache, results ETag and 304", "[schema]") {
  CHECK(has_header(response("post", "/v1/jobs", "202"), "Location"));
  CHECK(has_header(response("post", "/v1/sweeps", "202"), "Location"));
  CHECK(has_header(response("post", "/v1/fits", "201"), "Location"));
  CHECK(has_header(response("post", "/v1/fits", "201"), "X-Cache"));
  CHECK(has_header(response("post", "/v1/fits", "200"), "X-Cache"));
  for (const std::string path : {"/v1/fits/{id}", "/v1/jobs/{id}/result", "/v1/jobs/{id}/plot.svg",
                                 "/v1/fits/{id}/plot.svg", "/v1/sweeps/{id}/result"}) {
    INFO(path);
    CHECK(has_header(response("get", path, "200"), "ETag"));
    CHECK(response("get", path, "304").contains("headers"));
    bool conditional = false;
    for (const json& p : operation("get", path).value("parameters", json::array())) {
      conditional = conditional || dereference(p)["name"] == "If-None-Match";
    }
    CHECK(conditional);
  }
  CHECK(response("get", "/v1/jobs/{id}/plot.svg", "200")["content"].contains("image/svg+xml"));
  CHECK(response("get", "/metrics", "200")["content"].contains("text/plain"));
}

TEST_CASE("schemas keep to the subset draft-07 and OpenAPI 3.1 share", "[schema]") {
  const std::set<std::string> keywords = {"type",
                                          "description",
                                          "properties",
                                          "required",
                                          "additionalProperties",
                                          "items",
                                          "enum",
                                          "minimum",
                                          "maximum",
                                          "exclusiveMinimum",
                                          "exclusiveMaximum",
                                          "minItems",
                                          "maxItems",
                                          "minLength",
                                          "oneOf",
                                          "not",
                                          "$ref",
                                          "format",
                                          "default"};
  std::function<void(const json&, const std::string&)> check_schema =
      [&](const json& schema, const std::string& pointer) {
        INFO(pointer);
        REQUIRE(schema.is_object());
        for (const auto& [key, value] : schema.items()) {
          INFO("keyword " << key);
          CHECK(keywords.count(key) == 1);
          if (key == "exclusiveMinimum" || key == "exclusiveMaximum") CHECK(value.is_number());
        }
        if (schema.contains("properties")) {
          // Unknown fields are rejected here, and only here: the typed readers rely on it.
          CHECK(schema.value("additionalProperties", json(true)) == json(false));
          for (const auto& [name, sub] : schema["properties"].items()) {
            check_schema(sub, pointer + "/properties/" + name);
          }
          for (const json& name : schema.value("required", json::array())) {
            CHECK(schema["properties"].contains(name.get<std::string>()));
          }
        }
        if (schema.contains("items")) check_schema(schema["items"], pointer + "/items");
        if (schema.contains("not")) check_schema(schema["not"], pointer + "/not");
        for (const json& branch : schema.value("oneOf", json::array())) {
          check_schema(branch, pointer + "/oneOf");
        }
        if (schema.contains("additionalProperties") && schema["additionalProperties"].is_object()) {
          check_schema(schema["additionalProperties"], pointer + "/additionalProperties");
        }
      };
  for (const auto& [name, schema] : openapi()["components"]["schemas"].items()) {
    check_schema(schema, "/components/schemas/" + name);
  }
}
