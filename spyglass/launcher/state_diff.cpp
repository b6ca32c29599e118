#include "state_diff.h"

#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "launch_error.h"

namespace {

using json = nlohmann::json;

json read_dump(const std::string &path) {
    std::ifstream in(path);
    if (!in) fail("--diff " + path, "cannot be read");
    json dump;
    try {
        dump = json::parse(in);  // strict: NaN and Infinity are no JSON
    } catch (const json::parse_error &e) {
        fail("--diff " + path, std::string("not JSON: ") + e.what());
    }
    if (!dump.is_object() || !dump.contains("version") || !dump.contains("call"))
        fail("--diff " + path, "not a --dump-state-at file (no \"version\" and \"call\")");
    return dump;
}

// Every leaf under `value`, by its dotted key: objects are walked, arrays are one value.
void flatten(const json &value, const std::string &key, std::map<std::string, json> &out) {
    if (value.is_object() && !value.empty()) {
        for (const auto &[name, member] : value.items()) flatten(member, key.empty() ? name : key + "." + name, out);
        return;
    }
    out[key] = value;
}

std::map<std::string, json> compared_part(const json &dump) {
    std::map<std::string, json> leaves;
    for (const char *section : {"context", "pending_errors", "state", "indexed", "why"})
        if (dump.contains(section)) flatten(dump[section], section, leaves);
    return leaves;
}

}  // namespace

int diff_state_dumps(const std::string &a, const std::string &b, std::ostream &out) {
    const std::map<std::string, json> left = compared_part(read_dump(a)), right = compared_part(read_dump(b));
    std::map<std::string, std::pair<std::string, std::string>> differing;
    for (const auto &[key, value] : left) {
        auto other = right.find(key);
        if (other == right.end()) differing[key] = {value.dump(), "(absent)"};
        else if (other->second != value) differing[key] = {value.dump(), other->second.dump()};
    }
    for (const auto &[key, value] : right)
        if (!left.count(key)) differing[key] = {"(absent)", value.dump()};
    for (const auto &[key, values] : differing) out << key << ": " << values.first << " -> " << values.second << '\n';
    return differing.empty() ? 0 : 1;
}
