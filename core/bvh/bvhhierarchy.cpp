// The HIERARCHY section: an iterative parser (a stack of open nodes, no recursion, so that
// deeply nested files cannot overflow the call stack).

#include "bvh/bvhparse.h"

#include <charconv>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace kg::core::bvhparse {
namespace {

struct Token {
    std::string_view text;
    int line = 0;
    int column = 0;
};

// Splits lines into whitespace-separated tokens; '{' and '}' are tokens of their own.
class Tokenizer {
public:
    Tokenizer(LineReader& lines) : m_lines(lines) {}

    // The next token, reading further lines as needed; false at the end of the input.
    bool next(Token& token) {
        while (m_index >= m_tokens.size())
            if (!loadLine())
                return false;
        token = m_tokens[m_index++];
        return true;
    }
    // The tokens left on the current line (consumed).
    std::vector<Token> restOfLine() {
        std::vector<Token> rest(m_tokens.begin() + static_cast<std::ptrdiff_t>(m_index),
                                m_tokens.end());
        m_index = m_tokens.size();
        return rest;
    }
    // The tokens left on the current line before the first brace (consumed; the brace is not).
    std::vector<Token> restOfLineBeforeBrace() {
        std::vector<Token> rest;
        while (m_index < m_tokens.size() && m_tokens[m_index].text != "{" &&
               m_tokens[m_index].text != "}")
            rest.push_back(m_tokens[m_index++]);
        return rest;
    }
    // The raw text after the last token returned, trimmed (consumed), and its column.
    std::string_view restOfLineText(int& column) {
        std::size_t from = m_index > 0 ? tokenEnd(m_tokens[m_index - 1]) : 0;
        m_index = m_tokens.size();
        std::string_view rest = std::string_view(m_line).substr(from);
        std::string_view trimmed = trim(rest);
        column =
            static_cast<int>(from + static_cast<std::size_t>(trimmed.data() - rest.data())) + 1;
        return trimmed;
    }
    int line() const { return m_lines.lineNumber(); }
    // The line that stopped the tokenizer for being too long, or 0.
    int tooLongLine() const { return m_tooLong; }

private:
    std::size_t tokenEnd(const Token& token) const {
        return static_cast<std::size_t>(token.column - 1) + token.text.size();
    }
    // A hierarchy line longer than this is not BVH (a joint name or a CHANNELS line is short);
    // refusing it keeps a hostile file from making us tokenise hundreds of megabytes.
    static constexpr std::size_t kLongestLine = 1 << 20;

    bool loadLine() {
        std::string_view raw;
        if (!m_lines.next(raw))
            return false;
        if (raw.size() > kLongestLine) {
            m_tooLong = m_lines.lineNumber();
            return false;
        }
        m_line.assign(raw);
        m_tokens.clear();
        m_index = 0;
        std::string_view text = m_line;
        std::size_t i = 0;
        while (i < text.size()) {
            if (isBlank(text[i])) {
                ++i;
                continue;
            }
            std::size_t start = i;
            if (text[i] == '{' || text[i] == '}')
                ++i;
            else
                while (i < text.size() && !isBlank(text[i]) && text[i] != '{' && text[i] != '}')
                    ++i;
            m_tokens.push_back(
                {text.substr(start, i - start), m_lines.lineNumber(), static_cast<int>(start) + 1});
        }
        return true;
    }

    LineReader& m_lines;
    std::string m_line;
    std::vector<Token> m_tokens;
    std::size_t m_index = 0;
    int m_tooLong = 0;
};

struct OpenNode {
    int index = 0;
    bool hasOffset = false;
    bool hasChannels = false;
};

class HierarchyParser {
public:
    HierarchyParser(LineReader& lines, const std::string& file, Clip& clip)
        : m_tokens(lines), m_file(file), m_clip(clip) {}

    Status run() {
        Token token;
        if (!m_tokens.next(token))
            return endOfInput(1, "empty file: expected HIERARCHY");
        if (!equalsIgnoringCase(token.text, "HIERARCHY"))
            return error(token, "expected HIERARCHY at the start of the file, found '" +
                                    std::string(token.text) + "'");
        if (Status s = expectLineEnd("HIERARCHY"); !s)
            return s;
        while (m_tokens.next(token)) {
            Status step = m_open.empty() ? topLevel(token) : insideNode(token);
            if (!step)
                return step;
            if (m_sawMotion)
                return Done{};
        }
        if (!m_open.empty())
            return endOfInput(m_tokens.line(), "unexpected end of file inside " +
                                                   describe(m_open.back().index) +
                                                   ": a '}' is missing");
        return endOfInput(m_tokens.line(), "unexpected end of file: MOTION is missing");
    }

private:
    Status topLevel(const Token& token) {
        if (equalsIgnoringCase(token.text, "ROOT"))
            return openJoint(token, -1);
        if (equalsIgnoringCase(token.text, "MOTION")) {
            if (m_clip.nodes.empty())
                return error(token, "the hierarchy has no ROOT");
            m_sawMotion = true;
            return expectLineEnd("MOTION");
        }
        if (token.text == "}")
            return error(token, "unexpected '}': no joint is open");
        return error(token, "expected ROOT or MOTION, found '" + std::string(token.text) + "'");
    }

    Status insideNode(const Token& token) {
        OpenNode& open = m_open.back();
        bool endSite = m_clip.nodes[static_cast<size_t>(open.index)].endSite;
        if (equalsIgnoringCase(token.text, "OFFSET"))
            return readOffset(token, open);
        if (equalsIgnoringCase(token.text, "CHANNELS") && !endSite)
            return readChannels(token, open);
        if (equalsIgnoringCase(token.text, "JOINT") && !endSite)
            return openJoint(token, open.index);
        if (equalsIgnoringCase(token.text, "End") && !endSite)
            return openEndSite(token, open.index);
        if (token.text == "}")
            return closeNode(token);
        if (equalsIgnoringCase(token.text, "MOTION"))
            return error(token, "MOTION inside " + describe(open.index) + ": a '}' is missing");
        return error(token,
                     "unexpected '" + std::string(token.text) + "' in " + describe(open.index));
    }

    Status openJoint(const Token& keyword, int parent) {
        int column = 0;
        std::string_view name = m_tokens.restOfLineText(column);
        bool braceOnLine = !name.empty() && name.back() == '{';
        if (braceOnLine)
            name = trim(name.substr(0, name.size() - 1));
        if (name.empty())
            return error(keyword, std::string(keyword.text) + " without a name");
        // A brace inside a name could not be written back: "JOINT a{" reads as "a" and a '{'.
        if (name.find_first_of("{}") != std::string_view::npos)
            return error(keyword.line, column,
                         "the name of this " + std::string(keyword.text) +
                             " holds a brace ('{' or '}'), which a BVH name cannot");
        ClipNode node;
        node.name.assign(name);
        node.parent = parent;
        noteName(node.name, keyword.line);
        std::string what = std::string(keyword.text) + " " + node.name;
        return pushNode(std::move(node), braceOnLine, what);
    }

    Status openEndSite(const Token& keyword, int parent) {
        Token site;
        if (!m_tokens.next(site) || !equalsIgnoringCase(site.text, "Site"))
            return error(keyword, "expected 'End Site'");
        int column = 0;
        std::string_view rest = m_tokens.restOfLineText(column); // a name after End Site is ignored
        ClipNode node;
        node.parent = parent;
        node.endSite = true;
        bool braceOnLine = !rest.empty() && rest.back() == '{';
        return pushNode(std::move(node), braceOnLine, "End Site");
    }

    Status pushNode(ClipNode node, bool braceOnLine, const std::string& what) {
        if (!braceOnLine) {
            Token brace;
            if (!m_tokens.next(brace))
                return error(m_tokens.line(), 1,
                             "unexpected end of file: expected '{' after " + what);
            if (brace.text != "{")
                return error(brace, "expected '{' after " + what + ", found '" +
                                        std::string(brace.text) + "'");
        }
        m_clip.nodes.push_back(std::move(node));
        m_open.push_back({static_cast<int>(m_clip.nodes.size()) - 1});
        return Done{};
    }

    Status closeNode(const Token& brace) {
        OpenNode open = m_open.back();
        if (!open.hasOffset)
            return error(brace, describe(open.index) + " has no OFFSET");
        m_open.pop_back();
        return Done{};
    }

    Status readOffset(const Token& keyword, OpenNode& open) {
        if (open.hasOffset)
            return error(keyword, "a second OFFSET in " + describe(open.index));
        std::vector<Token> values = m_tokens.restOfLineBeforeBrace();
        if (values.size() != 3)
            return error(keyword,
                         "OFFSET needs exactly 3 numbers, found " + std::to_string(values.size()));
        double xyz[3];
        for (int i = 0; i < 3; ++i)
            if (Status s = parseNumber(values[static_cast<size_t>(i)], xyz[i]); !s)
                return s;
        m_clip.nodes[static_cast<size_t>(open.index)].offset = {xyz[0], xyz[1], xyz[2]};
        open.hasOffset = true;
        return Done{};
    }

    Status readChannels(const Token& keyword, OpenNode& open) {
        if (open.hasChannels)
            return error(keyword, "a second CHANNELS in " + describe(open.index));
        std::vector<Token> rest = m_tokens.restOfLine();
        if (rest.empty())
            return error(keyword, "CHANNELS without a count");
        int count = 0;
        const Token& countToken = rest.front();
        auto [end, ec] = std::from_chars(countToken.text.data(),
                                         countToken.text.data() + countToken.text.size(), count);
        if (ec != std::errc() || end != countToken.text.data() + countToken.text.size() ||
            count < 0)
            return error(countToken, "the CHANNELS count '" + std::string(countToken.text) +
                                         "' is not a whole number");
        if (static_cast<std::size_t>(count) != rest.size() - 1)
            return error(countToken, "CHANNELS declares " + std::to_string(count) +
                                         " channels but names " + std::to_string(rest.size() - 1));
        std::vector<Channel>& channels = m_clip.nodes[static_cast<size_t>(open.index)].channels;
        for (std::size_t i = 1; i < rest.size(); ++i) {
            std::optional<Channel> channel = channelFromName(rest[i].text);
            if (!channel)
                return error(rest[i], "unknown channel '" + std::string(rest[i].text) + "'");
            for (Channel seen : channels)
                if (seen == *channel)
                    return error(rest[i], "the channel " + std::string(channelName(*channel)) +
                                              " appears twice in " + describe(open.index));
            channels.push_back(*channel);
        }
        open.hasChannels = true;
        return Done{};
    }

    Status parseNumber(const Token& token, double& value) {
        const char* begin = token.text.data();
        const char* end = begin + token.text.size();
        if (begin != end && *begin == '+')
            ++begin;
        auto [stop, ec] = std::from_chars(begin, end, value);
        if (ec != std::errc() || stop != end)
            return error(token, "'" + std::string(token.text) + "' is not a number");
        if (!std::isfinite(value))
            return error(token, "'" + std::string(token.text) + "' is not a finite number");
        return Done{};
    }

    Status expectLineEnd(const char* keyword) {
        std::vector<Token> rest = m_tokens.restOfLine();
        if (!rest.empty())
            return error(rest.front(), std::string("unexpected '") +
                                           std::string(rest.front().text) + "' after " + keyword);
        return Done{};
    }

    // One warning per name used more than once, counting the repeats (a hostile file may repeat
    // one name a hundred thousand times).
    void noteName(const std::string& name, int line) {
        auto [it, inserted] = m_names.emplace(name, NameUse{line, 0, 0});
        if (inserted)
            return;
        NameUse& use = it->second;
        if (use.repeats++ == 0) {
            use.warning = m_clip.warnings.size();
            m_clip.warnings.push_back({{}, line});
        }
        m_clip.warnings[use.warning].message =
            "duplicate joint name '" + name + "' (first on line " + std::to_string(use.firstLine) +
            ")" +
            (use.repeats > 1 ? ", used " + std::to_string(use.repeats + 1) + " times"
                             : std::string());
    }

    std::string describe(int index) const {
        const ClipNode& node = m_clip.nodes[static_cast<size_t>(index)];
        if (node.endSite)
            return "the End Site of '" + m_clip.displayName(node.parent) + "'";
        return "joint '" + node.name + "'";
    }

    // The error for input that ran out, unless a line too long for the hierarchy stopped it.
    Error endOfInput(int line, std::string message) const {
        if (const int tooLong = m_tokens.tooLongLine())
            return error(tooLong, 1,
                         "line " + std::to_string(tooLong) +
                             " is longer than 1 MiB: not a BVH hierarchy line");
        return error(line, 1, std::move(message));
    }

    Error error(const Token& token, std::string message) const {
        return syntaxError(m_file, token.line, token.column, std::move(message));
    }
    Error error(int line, int column, std::string message) const {
        return syntaxError(m_file, line, column, std::move(message));
    }

    Tokenizer m_tokens;
    const std::string& m_file;
    Clip& m_clip;
    std::vector<OpenNode> m_open;
    struct NameUse {
        int firstLine;
        std::size_t warning;
        int repeats;
    };
    std::unordered_map<std::string, NameUse> m_names;
    bool m_sawMotion = false;
};

} // namespace

Status parseHierarchy(LineReader& lines, const std::string& file, Clip& clip) {
    return HierarchyParser(lines, file, clip).run();
}

} // namespace kg::core::bvhparse
