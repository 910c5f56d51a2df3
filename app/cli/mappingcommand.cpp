// mapping: the suggested joint mapping of a BVH file.

#include "args.h"
#include "commands.h"
#include "loading.h"

#include "mapping/mappingsuggest.h"
#include "util/atomicfile.h"
#include "util/json.h"

#include <iostream>
#include <nlohmann/json.hpp>

namespace kg::cli {
namespace {

constexpr const char* kMappingHelp = R"(usage: kinetograph-cli mapping FILE.bvh [-o MAP.json]

Suggests a joint mapping for the file's skeleton and prints it as JSON (or saves it to MAP.json,
a preset that notate --mapping reads). The "suggestion" member says which skeleton family was
recognised, how sure the suggestion is, which columns could not be mapped (also named on
standard error), and for every column what placed it ("by": name, mirror, shape, not in the rig,
missing) and why. notate and roundtrip refuse a suggestion with a column placed by shape alone
or missing, unless given --accept-suggestion.
)";

} // namespace

nlohmann::json suggestionJson(const core::MappingSuggestion& suggestion) {
    nlohmann::json json = core::mappingToJson(suggestion.mapping);
    nlohmann::json unmapped = nlohmann::json::array();
    for (const core::ColumnKey& key : suggestion.unmapped)
        unmapped.push_back(core::columnKeyText(key));
    nlohmann::json topology = nlohmann::json::array();
    for (const core::ColumnKey& key : suggestion.byTopology)
        topology.push_back(core::columnKeyText(key));
    nlohmann::json evidence = nlohmann::json::array();
    for (const core::ColumnEvidence& e : suggestion.evidence)
        evidence.push_back({{"column", core::columnKeyText(e.column)},
                            {"by", core::evidenceName(e.how)},
                            {"why", e.why}});
    json["suggestion"] = {{"family", suggestion.family}, {"confidence", suggestion.confidence},
                          {"sure", suggestion.sure},     {"unmapped", unmapped},
                          {"by_topology", topology},     {"columns", evidence}};
    return json;
}

void reportUnmapped(const core::MappingSuggestion& suggestion) {
    if (suggestion.unmapped.empty())
        return;
    std::cerr << "kinetograph-cli: could not map:";
    for (const core::ColumnKey& key : suggestion.unmapped)
        std::cerr << ' ' << core::columnKeyText(key);
    std::cerr << "\n";
}

int runMapping(const Arguments& argv) {
    ClipStart start = startWithClip(argv, {{"-o", "--position-rule"}, {}}, "mapping", kMappingHelp);
    if (!start.clip)
        return start.exitCode;
    const Args* args = &*start.args;
    std::optional<core::Clip>& clip = start.clip;
    const core::MappingSuggestion suggestion = core::suggestMapping(*clip);
    const std::string text = core::dumpJson(suggestionJson(suggestion), 2) + "\n";
    reportUnmapped(suggestion);
    if (auto out = args->value("-o")) {
        if (core::Status s = core::writeFileAtomically(*out, text); failed(s))
            return kBadInput;
        return kDone;
    }
    std::cout << text;
    return kDone;
}

} // namespace kg::cli
