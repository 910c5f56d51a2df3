#include "mapping/jointnames.h"

#include <cctype>

namespace kg::core {
namespace {

bool isUpper(char c) {
    return c >= 'A' && c <= 'Z';
}
bool isLower(char c) {
    return c >= 'a' && c <= 'z';
}
bool isDigit(char c) {
    return c >= '0' && c <= '9';
}
bool isSeparator(char c) {
    return c == '_' || c == '.' || c == '-' || c == ' ' || c == ':';
}

std::string lowercase(std::string_view text) {
    std::string out(text);
    for (char& c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool startsWithWord(std::string_view text, std::string_view word) {
    return lowercase(text.substr(0, word.size())) == word;
}

// 3ds Max Biped names: "Bip01 L Thigh". Drops the "Bip01" word; a lone L or R word is the side.
Side takeBipedSide(std::string_view& name, std::string& storage) {
    if (!startsWithWord(name, "bip"))
        return Side::Centre;
    std::size_t word = name.find_first_of(" _");
    if (word == std::string_view::npos)
        return Side::Centre;
    std::string_view rest = name.substr(word + 1);
    Side side = Side::Centre;
    if (rest.size() > 2 && isSeparator(rest[1]) && (rest[0] == 'L' || rest[0] == 'R')) {
        side = rest[0] == 'L' ? Side::Left : Side::Right;
        rest = rest.substr(2);
    }
    storage.assign(rest);
    name = storage;
    return side;
}

// Removes a side marker from `name` and returns the side it gave.
Side takeSide(std::string_view& name) {
    auto take = [&](std::size_t prefix, std::size_t suffix, Side side) {
        name = name.substr(prefix, name.size() - prefix - suffix);
        return side;
    };
    for (auto [word, side] : {std::pair{"left", Side::Left}, std::pair{"right", Side::Right}}) {
        const std::size_t n = std::string_view(word).size();
        if (name.size() > n && startsWithWord(name, word))
            return take(n, 0, side);
        if (name.size() > n && lowercase(name.substr(name.size() - n)) == word)
            return take(0, n, side);
    }
    if (name.size() > 2) {
        const char last = name[name.size() - 1];
        const char beforeLast = name[name.size() - 2];
        if (isSeparator(beforeLast) && (last == 'L' || last == 'l'))
            return take(0, 2, Side::Left);
        if (isSeparator(beforeLast) && (last == 'R' || last == 'r'))
            return take(0, 2, Side::Right);
        const char first = name[0];
        const char second = name[1];
        const bool marker = isSeparator(second) || isUpper(second);
        if ((first == 'L' || first == 'l') && marker &&
            !(isUpper(first) && isUpper(second) && isUpper(name[2])))
            return take(isSeparator(second) ? 2 : 1, 0, Side::Left);
        if ((first == 'R' || first == 'r') && marker &&
            !(isUpper(first) && isUpper(second) && isUpper(name[2])))
            return take(isSeparator(second) ? 2 : 1, 0, Side::Right);
    }
    return Side::Centre;
}

} // namespace

JointName parseJointName(std::string_view name) {
    // A namespace such as "mixamorig:" or "Character1:" is not part of the joint's name.
    if (std::size_t colon = name.rfind(':');
        colon != std::string_view::npos && colon + 1 < name.size())
        name = name.substr(colon + 1);
    JointName out;
    std::string biped;
    out.side = takeBipedSide(name, biped);
    if (out.side == Side::Centre)
        out.side = takeSide(name);
    std::string digits;
    for (char c : name) {
        if (isDigit(c))
            digits += c;
        else if (isLower(c) || isUpper(c)) {
            if (!digits.empty()) { // a number inside the word ("toe1-1") stays part of it
                out.word += digits;
                digits.clear();
            }
            out.word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        } else if (!digits.empty() && isSeparator(c)) {
            out.word += digits;
            digits.clear();
        }
    }
    if (!digits.empty() && digits.size() <= 3)
        out.index = std::stoi(digits);
    else
        out.word += digits;
    return out;
}

} // namespace kg::core
