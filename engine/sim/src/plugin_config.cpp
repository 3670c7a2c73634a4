// The configuration keys a plugin reports (ABI 1.4, the descriptor's optional config_keys):
// copied out of the library and checked.
#include <cmath>
#include <cstddef>
#include <cstring>
#include <set>
#include <string>

#include "plugin_host_internal.hpp"
#include "usvsim/plugin_host.hpp"

namespace usvsim {

namespace {

// More keys than any controller has: a count beyond it is a corrupt table.
constexpr uint32_t kMaxConfigKeys = 4096;
// The 1.4 entry: every field up to and including doc.
constexpr size_t kKeySize_1_4 = offsetof(usvsim_config_key, doc) + sizeof(const char*);
constexpr size_t kTableSize_1_4 = offsetof(usvsim_config_table, keys) + sizeof(const void*);

std::string text_or_empty(const char* s) { return s != nullptr ? std::string(s) : std::string(); }

PluginConfigKey copy_key(const usvsim_config_key& k, const std::string& who, uint32_t i) {
  auto bad = [&](const std::string& what) {
    return PluginError(who + ": configuration key " + std::to_string(i) + " " + what);
  };
  if (k.key == nullptr || k.key[0] == '\0') throw bad("has no name");
  PluginConfigKey out;
  out.key = k.key;
  out.default_value = k.default_value;
  out.kind = k.kind;
  out.unit = text_or_empty(k.unit);
  out.doc = text_or_empty(k.doc);
  if (!std::isfinite(out.default_value)) throw bad("'" + out.key + "' has a non-finite default");
  if (out.kind != USVSIM_KEY_NUMBER && out.kind != USVSIM_KEY_FLAG) {
    throw bad("'" + out.key + "' has the unknown kind " + std::to_string(out.kind));
  }
  if (out.kind == USVSIM_KEY_FLAG && out.default_value != 0.0 && out.default_value != 1.0) {
    throw bad("'" + out.key + "' is a flag with a default other than 0 or 1");
  }
  return out;
}

}  // namespace

std::optional<PluginConfigKeys> read_config_keys(const usvsim_controller_descriptor& d,
                                                 const std::string& library) {
  // A 1.0-1.3 descriptor ends before config_keys (the ABI header's USVSIM_HAS_FIELD, without
  // its C casts).
  if (d.struct_size < USVSIM_DESCRIPTOR_SIZE_1_3 + sizeof(d.config_keys)) return std::nullopt;
  if (d.config_keys == nullptr) return std::nullopt;
  const usvsim_config_table* t = d.config_keys();
  const std::string who = "controller plugin library '" + library + "'";
  if (t == nullptr) return std::nullopt;
  if (t->struct_size < kTableSize_1_4 || t->key_size < kKeySize_1_4) {
    throw PluginError(who + ": its configuration table declares " + std::to_string(t->struct_size) +
                      " / " + std::to_string(t->key_size) +
                      " bytes (table / key), shorter than ABI 1.4's " +
                      std::to_string(kTableSize_1_4) + " / " + std::to_string(kKeySize_1_4));
  }
  if (t->n_keys > kMaxConfigKeys || (t->n_keys > 0 && t->keys == nullptr)) {
    throw PluginError(who + ": its configuration table has " + std::to_string(t->n_keys) +
                      " keys " + (t->keys == nullptr ? "and no array" : "(corrupt)"));
  }
  PluginConfigKeys keys;
  std::set<std::string> seen;
  const auto* base = reinterpret_cast<const unsigned char*>(t->keys);
  for (uint32_t i = 0; i < t->n_keys; ++i) {
    usvsim_config_key k{};  // the 1.4 prefix of the plugin's entry, whatever its size
    std::memcpy(&k, base + static_cast<size_t>(i) * t->key_size, kKeySize_1_4);
    keys.push_back(copy_key(k, who, i));
    if (!seen.insert(keys.back().key).second) {
      throw PluginError(who + ": configuration key '" + keys.back().key + "' is listed twice");
    }
  }
  return keys;
}

std::optional<PluginConfigKeys> plugin_config_keys(const std::string& name_or_path) {
  const std::filesystem::path path = find_plugin(name_or_path);
  const PluginInfo probe = probe_plugin(path);
  if (!probe.error.empty()) throw PluginError(probe.error);
  plugin_detail::Library lib;
  plugin_detail::open_library(path, lib);
  return read_config_keys(*lib.desc, path.string());
}

std::optional<PluginConfigKeys> ControllerPlugin::config_keys() const {
  return read_config_keys(*descriptor_, path_.string());
}

}  // namespace usvsim
