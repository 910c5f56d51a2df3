#include "notation/columns.h"

#include <algorithm>
#include <array>

namespace kg::core {
namespace {

constexpr std::array<std::string_view, 9> kPartNames = {
    "support", "thigh", "lower_leg", "foot", "upper_arm", "lower_arm", "hand", "torso", "head"};
constexpr std::array<BodyPart, 7> kSidedParts = {
    BodyPart::Support,  BodyPart::Thigh,    BodyPart::LowerLeg, BodyPart::Foot,
    BodyPart::UpperArm, BodyPart::LowerArm, BodyPart::Hand};

bool isSided(BodyPart part) {
    return part != BodyPart::Torso && part != BodyPart::Head;
}

// Whether `side` is one `part` may have: torso and head have none, the support columns both
// sides and `support` (signs across both) in the centre.
bool sideAllowed(BodyPart part, Side side) {
    if (part == BodyPart::Support)
        return true;
    return isSided(part) != (side == Side::Centre);
}

constexpr std::size_t kSides = 3;

std::size_t keyIndex(const ColumnKey& key) {
    return static_cast<std::size_t>(key.side) * kPartNames.size() +
           static_cast<std::size_t>(key.part);
}

// Every side and part's place in the order of their key texts, worked out once: maps keyed by
// column are searched in every redraw, and making the texts each time cost a third of it.
const std::array<int, kSides * kPartNames.size()>& textRanks() {
    static const auto ranks = [] {
        std::array<ColumnKey, kSides * kPartNames.size()> keys;
        for (std::size_t side = 0; side < kSides; ++side)
            for (std::size_t part = 0; part < kPartNames.size(); ++part)
                keys[side * kPartNames.size() + part] = {static_cast<Side>(side),
                                                         static_cast<BodyPart>(part)};
        std::sort(keys.begin(), keys.end(), [](const ColumnKey& a, const ColumnKey& b) {
            return columnKeyText(a) < columnKeyText(b);
        });
        std::array<int, kSides * kPartNames.size()> rank{};
        for (std::size_t i = 0; i < keys.size(); ++i)
            rank[keyIndex(keys[i])] = static_cast<int>(i);
        return rank;
    }();
    return ranks;
}

} // namespace

bool operator<(const ColumnKey& a, const ColumnKey& b) {
    return textRanks()[keyIndex(a)] < textRanks()[keyIndex(b)];
}

std::string_view bodyPartName(BodyPart part) {
    return kPartNames[static_cast<std::size_t>(part)];
}

std::string columnKeyText(const ColumnKey& key) {
    std::string text;
    if (key.side == Side::Left)
        text = "L.";
    else if (key.side == Side::Right)
        text = "R.";
    text += bodyPartName(key.part);
    return text;
}

std::optional<ColumnKey> parseColumnKey(std::string_view text) {
    Side side = Side::Centre;
    if (text.substr(0, 2) == "L.")
        side = Side::Left;
    else if (text.substr(0, 2) == "R.")
        side = Side::Right;
    std::string_view name = side == Side::Centre ? text : text.substr(2);
    for (std::size_t i = 0; i < kPartNames.size(); ++i) {
        if (kPartNames[i] != name)
            continue;
        const auto part = static_cast<BodyPart>(i);
        if (!sideAllowed(part, side))
            return std::nullopt;
        return ColumnKey{side, part};
    }
    return std::nullopt;
}

const std::vector<ColumnKey>& allColumns() {
    static const std::vector<ColumnKey> columns = [] {
        std::vector<ColumnKey> out;
        for (auto it = kSidedParts.rbegin(); it != kSidedParts.rend(); ++it)
            out.push_back({Side::Left, *it});
        out.push_back({Side::Centre, BodyPart::Support});
        for (BodyPart part : kSidedParts)
            out.push_back({Side::Right, part});
        out.push_back({Side::Centre, BodyPart::Torso});
        out.push_back({Side::Centre, BodyPart::Head});
        return out;
    }();
    return columns;
}

const std::vector<ColumnKey>& mappableColumns() {
    static const std::vector<ColumnKey> columns = [] {
        std::vector<ColumnKey> out;
        for (const ColumnKey& key : allColumns())
            if (key.part != BodyPart::Support)
                out.push_back(key);
        return out;
    }();
    return columns;
}

const std::vector<ColumnKey>& supportColumns() {
    static const std::vector<ColumnKey> columns = {{Side::Left, BodyPart::Support},
                                                   {Side::Centre, BodyPart::Support},
                                                   {Side::Right, BodyPart::Support}};
    return columns;
}

bool isLegGesture(const ColumnKey& key) {
    return key.part == BodyPart::Thigh || key.part == BodyPart::LowerLeg ||
           key.part == BodyPart::Foot;
}

int staffSlot(const ColumnKey& key) {
    if (key.part == BodyPart::Support && key.side == Side::Centre)
        return 0; // on the centre line, across both support columns
    if (!isSided(key.part))
        return static_cast<int>(kSidedParts.size()) + (key.part == BodyPart::Torso ? 1 : 2);
    const int distance = static_cast<int>(key.part) + 1; // support is next to the centre line
    return key.side == Side::Left ? -distance : distance;
}

} // namespace kg::core
