#pragma once
// Line and token scanning shared by the text mesh readers (ASCII STL, OBJ, MTL). Internal.

#include <charconv>
#include <cstddef>
#include <string_view>

namespace simox::geometry::detail
{

inline bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/// Walks a buffer line by line and each line token by token, counting lines for messages.
class TextScanner
{
public:
    explicit TextScanner(std::string_view text) : text_(text) {}

    /// Moves to the next line; false at the end of the text.
    bool nextLine()
    {
        if (pos_ >= text_.size())
            return false;
        const std::size_t end = text_.find('\n', pos_);
        line_ = text_.substr(pos_, end == std::string_view::npos ? std::string_view::npos : end - pos_);
        pos_ = end == std::string_view::npos ? text_.size() : end + 1;
        cursor_ = 0;
        ++lineNumber_;
        return true;
    }

    /// The next blank-separated token of the current line, or "" at its end.
    std::string_view token()
    {
        while (cursor_ < line_.size() && isBlank(line_[cursor_]))
            ++cursor_;
        const std::size_t start = cursor_;
        while (cursor_ < line_.size() && !isBlank(line_[cursor_]))
            ++cursor_;
        return line_.substr(start, cursor_ - start);
    }

    /// The rest of the current line without surrounding blanks.
    std::string_view rest()
    {
        while (cursor_ < line_.size() && isBlank(line_[cursor_]))
            ++cursor_;
        std::size_t end = line_.size();
        while (end > cursor_ && isBlank(line_[end - 1]))
            --end;
        const std::string_view out = line_.substr(cursor_, end - cursor_);
        cursor_ = line_.size();
        return out;
    }

    int lineNumber() const { return lineNumber_; }

private:
    std::string_view text_;
    std::string_view line_;
    std::size_t pos_ = 0;
    std::size_t cursor_ = 0;
    int lineNumber_ = 0;
};

/// Parses the whole token as a number; false when it is not one.
inline bool parseNumber(std::string_view token, double& value)
{
    if (token.empty())
        return false;
    const char* first = token.data();
    if (*first == '+')
        ++first;
    const auto [end, error] = std::from_chars(first, token.data() + token.size(), value);
    return error == std::errc() && end == token.data() + token.size();
}

inline bool parseInteger(std::string_view token, long long& value)
{
    if (token.empty())
        return false;
    const char* first = token.data();
    if (*first == '+')
        ++first;
    const auto [end, error] = std::from_chars(first, token.data() + token.size(), value);
    return error == std::errc() && end == token.data() + token.size();
}

/// Case-insensitive comparison with a lower-case keyword.
inline bool equalsKeyword(std::string_view token, std::string_view lowerKeyword)
{
    if (token.size() != lowerKeyword.size())
        return false;
    for (std::size_t i = 0; i < token.size(); ++i)
    {
        char c = token[i];
        if (c >= 'A' && c <= 'Z')
            c = static_cast<char>(c - 'A' + 'a');
        if (c != lowerKeyword[i])
            return false;
    }
    return true;
}

} // namespace simox::geometry::detail
