#pragma once
// The conversion template (docs/rules.md section 8): for each direction/level, optionally per
// column, a unit direction in the performer frame (x left, y up, z forward). A text file,
// specified in docs/formats/template.md.

#include "notation/columns.h"
#include "notation/symbolvalue.h"
#include "util/result.h"

#include <glm/vec3.hpp>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace kg::core {

class ConversionTemplate {
public:
    // The direction for `value` in `column`: the column's own row, else the general row;
    // nullopt for place/middle (which keeps the source's direction) or a value with no row.
    std::optional<glm::dvec3> direction(const ColumnKey& column, const SymbolValue& value) const;

    // The default template, built in (the same as templates/default.template).
    static const ConversionTemplate& standard();
    // Reads a template; a wrong line is refused as "file:line:col: message".
    static Result<ConversionTemplate> parse(std::string_view text, const std::string& file);
    static Result<ConversionTemplate> load(const std::string& path);

private:
    static std::uint32_t key(const SymbolValue& value) {
        return static_cast<std::uint32_t>(value.direction) * 3 +
               static_cast<std::uint32_t>(value.level);
    }
    std::map<std::uint32_t, glm::dvec3> m_general;
    std::map<std::pair<ColumnKey, std::uint32_t>, glm::dvec3> m_perColumn;
};

} // namespace kg::core
