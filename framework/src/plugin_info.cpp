#include "plugin_info.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cstdio>
#include <filesystem>

#include "schema.hpp"

namespace pelorus::host {
namespace {

std::string str(const char* s) {
  return s ? s : "";
}

std::string schema_id(const pel_port_descriptor_t& p) {
  return str(p.schema) + "/" + std::to_string(p.schema_version);
}

// 15 significant digits: what a user would type (0.0025, -60), not the last bit of a
// degree-to-radian round trip (-59.99999999999999); stable when regenerated.
std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.15g", v);
  return b;
}

nlohmann::ordered_json port_json(const pel_port_descriptor_t& p, bool input) {
  nlohmann::ordered_json j;
  j["name"] = str(p.name);
  j["id"] = p.id;
  j["schema"] = schema_id(p);
  if (input) {
    j["required"] = (p.flags & PEL_PORT_REQUIRED) != 0;
    j["multiple"] = (p.flags & PEL_PORT_MULTIPLE) != 0;
  }
  j["description"] = str(p.description);
  return j;
}

nlohmann::ordered_json param_json(const pel_param_descriptor_t& p) {
  nlohmann::ordered_json j;
  j["name"] = str(p.name);
  j["type"] = param_type_name(p.type);
  j["default"] = p.default_yaml ? nlohmann::ordered_json(p.default_yaml) : nullptr;
  j["required"] = (p.flags & PEL_PARAM_REQUIRED) != 0;
  if (p.flags & PEL_PARAM_HAS_MIN) j["min"] = p.min;
  if (p.flags & PEL_PARAM_HAS_MAX) j["max"] = p.max;
  if (p.choice_count > 0) {
    j["choices"] = nlohmann::ordered_json::array();
    for (uint32_t i = 0; i < p.choice_count; ++i) j["choices"].push_back(p.choices[i]);
  }
  j["unit"] = str(p.unit);
  j["description"] = str(p.description);
  return j;
}

void emit_port(YAML::Emitter& y, const pel_port_descriptor_t& p, bool input) {
  y << YAML::Flow << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << str(p.name);
  y << YAML::Key << "id" << YAML::Value << p.id;
  y << YAML::Key << "schema" << YAML::Value << schema_id(p);
  if (input) {
    y << YAML::Key << "required" << YAML::Value << ((p.flags & PEL_PORT_REQUIRED) != 0);
    if (p.flags & PEL_PORT_MULTIPLE) y << YAML::Key << "multiple" << YAML::Value << true;
  }
  if (p.description && *p.description)
    y << YAML::Key << "description" << YAML::Value << p.description;
  y << YAML::EndMap;
}

// The default is YAML text in the descriptor; it is emitted as YAML (a list stays a
// list), or as a string when it does not parse, which `pelorus validate` reports anyway.
// Numbers are re-spelt in their shortest form (the SDK writes defaults with 17 digits).
void emit_scalar(YAML::Emitter& y, const std::string& s) {
  double v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec == std::errc() && r.ptr == s.data() + s.size())
    y << number(v);
  else
    y << s;
}

void emit_default(YAML::Emitter& y, const char* text) {
  try {
    YAML::Node n = YAML::Load(text);
    if (n.IsScalar()) {
      emit_scalar(y, n.Scalar());
      return;
    }
    if (n.IsSequence()) {
      y << YAML::Flow << YAML::BeginSeq;
      for (const auto& e : n) {
        if (e.IsScalar())
          emit_scalar(y, e.Scalar());
        else
          y << e;
      }
      y << YAML::EndSeq;
      return;
    }
    if (n.IsMap()) {
      y << n;
      return;
    }
  } catch (const YAML::Exception&) {
  }
  y << YAML::DoubleQuoted << text;
}

void emit_param(YAML::Emitter& y, const pel_param_descriptor_t& p) {
  y << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << str(p.name);
  y << YAML::Key << "type" << YAML::Value << param_type_name(p.type);
  if (p.default_yaml) {
    y << YAML::Key << "default" << YAML::Value;
    emit_default(y, p.default_yaml);
  }
  if (p.flags & PEL_PARAM_REQUIRED) y << YAML::Key << "required" << YAML::Value << true;
  if (p.flags & PEL_PARAM_HAS_MIN) y << YAML::Key << "min" << YAML::Value << number(p.min);
  if (p.flags & PEL_PARAM_HAS_MAX) y << YAML::Key << "max" << YAML::Value << number(p.max);
  if (p.choice_count > 0) {
    y << YAML::Key << "choices" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (uint32_t i = 0; i < p.choice_count; ++i) y << p.choices[i];
    y << YAML::EndSeq;
  }
  if (p.unit && *p.unit) y << YAML::Key << "unit" << YAML::Value << p.unit;
  if (p.description && *p.description)
    y << YAML::Key << "description" << YAML::Value << p.description;
  y << YAML::EndMap;
}

void emit_plugin(YAML::Emitter& y, const std::string& id, const pel_plugin_descriptor_t& d) {
  y << YAML::BeginMap;
  y << YAML::Key << "id" << YAML::Value << id;
  y << YAML::Key << "kind" << YAML::Value << kind_name(d.kind);
  y << YAML::Key << "name" << YAML::Value << str(d.name);
  if (d.vendor && *d.vendor) y << YAML::Key << "vendor" << YAML::Value << d.vendor;
  y << YAML::Key << "version" << YAML::Value << str(d.version);
  y << YAML::Key << "description" << YAML::Value << str(d.description);
  y << YAML::Key << "inputs" << YAML::Value << YAML::BeginSeq;
  for (uint32_t i = 0; i < d.input_count; ++i) emit_port(y, d.inputs[i], true);
  y << YAML::EndSeq;
  y << YAML::Key << "outputs" << YAML::Value << YAML::BeginSeq;
  for (uint32_t i = 0; i < d.output_count; ++i) emit_port(y, d.outputs[i], false);
  y << YAML::EndSeq;
  y << YAML::Key << "params" << YAML::Value << YAML::BeginSeq;
  for (uint32_t i = 0; i < d.param_count; ++i) emit_param(y, d.params[i]);
  y << YAML::EndSeq;
  y << YAML::EndMap;
}

}  // namespace

std::string param_type_name(uint32_t type) {
  static const char* n[] = {"bool", "int", "double", "string", "path", "double[]", "yaml"};
  return type < 7 ? n[type] : "?";
}

// The registry keeps host-size copies of every descriptor (loader.cpp reads each
// plugin's arrays by its own stride), so plain indexing is safe here.
nlohmann::ordered_json registry_json(const PluginRegistry& reg) {
  nlohmann::ordered_json out;
  out["plugins"] = nlohmann::ordered_json::array();
  for (const auto& [id, p] : reg.plugins()) {
    const auto* d = p.desc;
    nlohmann::ordered_json j;
    j["id"] = id;
    j["kind"] = kind_name(d->kind);
    j["name"] = str(d->name);
    j["vendor"] = str(d->vendor);
    j["version"] = str(d->version);
    j["description"] = str(d->description);
    j["library"] = p.library->path;
    j["inputs"] = nlohmann::ordered_json::array();
    for (uint32_t i = 0; i < d->input_count; ++i)
      j["inputs"].push_back(port_json(d->inputs[i], true));
    j["outputs"] = nlohmann::ordered_json::array();
    for (uint32_t i = 0; i < d->output_count; ++i)
      j["outputs"].push_back(port_json(d->outputs[i], false));
    j["params"] = nlohmann::ordered_json::array();
    for (uint32_t i = 0; i < d->param_count; ++i) j["params"].push_back(param_json(d->params[i]));
    out["plugins"].push_back(std::move(j));
  }
  out["commands"] = nlohmann::ordered_json::array();
  for (const auto& [name, c] : reg.commands())
    out["commands"].push_back(
        {{"name", name}, {"summary", str(c.desc->summary)}, {"library", c.library->path}});
  // Message types declared by the libraries (the built-in ones are the ABI's).
  out["schemas"] = nlohmann::ordered_json::array();
  for (const auto& sc : all_schemas()) {
    if (sc.origin == "built-in") continue;
    auto field = [](const Field& f) {
      return nlohmann::ordered_json{{"name", f.name},     {"type", field_type_name(f.type)},
                                    {"offset", f.offset}, {"count", f.count},
                                    {"array", f.array},   {"unit", f.unit},
                                    {"doc", f.doc}};
    };
    nlohmann::ordered_json j{{"name", sc.name},      {"version", sc.version},
                             {"size", sc.size},      {"doc", sc.doc},
                             {"library", sc.origin}, {"layout", describe_schema(sc)}};
    j["fields"] = nlohmann::ordered_json::array();
    for (const auto& f : sc.fields) j["fields"].push_back(field(f));
    j["spans"] = nlohmann::ordered_json::array();
    for (const auto& sp : sc.spans) {
      nlohmann::ordered_json js{
          {"name", sp.name}, {"offset", sp.offset}, {"item_size", sp.item_size}, {"doc", sp.doc}};
      js["item_fields"] = nlohmann::ordered_json::array();
      for (const auto& f : sp.item_fields) js["item_fields"].push_back(field(f));
      j["spans"].push_back(std::move(js));
    }
    out["schemas"].push_back(std::move(j));
  }
  out["errors"] = nlohmann::ordered_json::array();
  for (const auto& e : reg.errors())
    out["errors"].push_back({{"library", e.path}, {"reason", e.reason}});
  return out;
}

std::string library_manifest_yaml(const PluginRegistry& reg, const std::string& library_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto same = [&](const std::string& p) { return fs::equivalent(p, library_path, ec); };
  bool any = false;
  YAML::Emitter y;
  y.SetIndent(2);
  y << YAML::BeginMap;
  y << YAML::Key << "library" << YAML::Value << fs::path(library_path).stem().string();
  y << YAML::Key << "plugins" << YAML::Value << YAML::BeginSeq;
  for (const auto& [id, p] : reg.plugins())
    if (same(p.library->path)) {
      emit_plugin(y, id, *p.desc);
      any = true;
    }
  y << YAML::EndSeq;
  y << YAML::Key << "commands" << YAML::Value << YAML::BeginSeq;
  for (const auto& [name, c] : reg.commands())
    if (same(c.library->path)) {
      y << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << name << YAML::Key
        << "summary" << YAML::Value << str(c.desc->summary) << YAML::EndMap;
      any = true;
    }
  y << YAML::EndSeq << YAML::EndMap;
  if (!any) return {};
  const std::string lib = fs::path(library_path).filename().string();
  return "# Generated from the descriptors compiled into " + lib +
         " by `pelorus plugins --manifest`\n"
         "# (scripts/manifests.sh); do not edit: change the plugin's descriptor and regenerate.\n"
         "# CTest's manifest check fails when this file and the library disagree.\n" +
         std::string(y.c_str()) + "\n";
}

}  // namespace pelorus::host
