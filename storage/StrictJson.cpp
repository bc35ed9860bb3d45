#include "storage/StrictJson.h"

#include <algorithm>
#include <set>
#include <string>
#include <vector>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

constexpr int kMaxDepth = 64;

class StrictJsonParser {
public:
    StrictJsonParser(const QByteArray& bytes, const QString& file) : m_bytes(bytes), m_file(file) {}

    std::optional<FileError> run()
    {
        // A UTF-8 byte-order mark is not JSON (RFC 8259 §8.1: must not be added).
        skipSpace();
        if (!value(0))
            return m_error;
        skipSpace();
        if (m_pos < m_bytes.size())
            fail(u"unexpected text after the JSON value"_s);
        return m_error;
    }

private:
    char peek() const { return m_pos < m_bytes.size() ? m_bytes[m_pos] : '\0'; }
    bool atEnd() const { return m_pos >= m_bytes.size(); }

    bool fail(const QString& message, qsizetype at = -1)
    {
        if (!m_error) {
            const auto [line, column] = textPosition(m_bytes, at < 0 ? m_pos : at);
            m_error = FileError{m_file, line, column, message};
        }
        return false;
    }

    void skipSpace()
    {
        while (!atEnd() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r'))
            ++m_pos;
    }

    bool value(int depth)
    {
        if (depth > kMaxDepth)
            return fail(u"nested deeper than %1 levels"_s.arg(kMaxDepth));
        if (atEnd())
            return fail(u"unexpected end of the file: a value is missing"_s);
        const char c = peek();
        if (c == '{')
            return object(depth);
        if (c == '[')
            return array(depth);
        if (c == '"') {
            std::u16string ignored;
            return string(&ignored);
        }
        if (c == '-' || (c >= '0' && c <= '9'))
            return number();
        for (const char* word : {"true", "false", "null"}) {
            const qsizetype n = qsizetype(std::char_traits<char>::length(word));
            if (m_bytes.mid(m_pos, n) == word) {
                m_pos += n;
                return true;
            }
        }
        if (c == '.')
            return fail(u"a number must start with a digit (write 0.5, not .5)"_s);
        return fail(u"unexpected character '%1'"_s.arg(QChar::fromLatin1(c).isPrint() ? QString(QChar::fromLatin1(c)) : u"\\x%1"_s.arg(int(uchar(c)), 2, 16, QChar(u'0'))));
    }

    bool object(int depth)
    {
        ++m_pos; // {
        std::set<std::u16string> keys;
        skipSpace();
        if (peek() == '}') {
            ++m_pos;
            return true;
        }
        for (;;) {
            skipSpace();
            if (peek() != '"')
                return fail(u"expected a key in double quotes"_s);
            const qsizetype keyAt = m_pos;
            std::u16string key;
            if (!string(&key))
                return false;
            if (!keys.insert(key).second)
                return fail(u"key '%1' appears twice in one object"_s.arg(QString::fromStdU16String(key)), keyAt);
            skipSpace();
            if (peek() != ':')
                return fail(u"expected ':' after a key"_s);
            ++m_pos;
            skipSpace();
            if (!value(depth + 1))
                return false;
            skipSpace();
            if (peek() == ',') {
                ++m_pos;
                skipSpace();
                if (peek() == '}')
                    return fail(u"a comma before '}' (trailing commas are not JSON)"_s);
                continue;
            }
            if (peek() == '}') {
                ++m_pos;
                return true;
            }
            return fail(u"expected ',' or '}' in an object"_s);
        }
    }

    bool array(int depth)
    {
        ++m_pos; // [
        skipSpace();
        if (peek() == ']') {
            ++m_pos;
            return true;
        }
        for (;;) {
            skipSpace();
            if (!value(depth + 1))
                return false;
            skipSpace();
            if (peek() == ',') {
                ++m_pos;
                skipSpace();
                if (peek() == ']')
                    return fail(u"a comma before ']' (trailing commas are not JSON)"_s);
                continue;
            }
            if (peek() == ']') {
                ++m_pos;
                return true;
            }
            return fail(u"expected ',' or ']' in a list"_s);
        }
    }

    static int hexDigit(char c)
    {
        if (c >= '0' && c <= '9')
            return c - '0';
        if (c >= 'a' && c <= 'f')
            return c - 'a' + 10;
        if (c >= 'A' && c <= 'F')
            return c - 'A' + 10;
        return -1;
    }

    /// A string; `decoded` receives its UTF-16 text with the escapes applied.
    bool string(std::u16string* decoded)
    {
        ++m_pos; // "
        QByteArray raw;
        for (;;) {
            if (atEnd())
                return fail(u"a string is not closed (missing '\"')"_s);
            const char c = m_bytes[m_pos];
            if (c == '"') {
                ++m_pos;
                *decoded += QString::fromUtf8(raw).toStdU16String();
                return true;
            }
            if (uchar(c) < 0x20)
                return fail(u"a raw control character (0x%1) in a string: write it as an escape"_s.arg(int(uchar(c)), 2, 16, QChar(u'0')));
            if (c != '\\') {
                raw += c;
                ++m_pos;
                continue;
            }
            const qsizetype escapeAt = m_pos;
            ++m_pos;
            const char e = peek();
            static const std::string simple = "\"\\/bfnrt";
            if (e != '\0' && simple.find(e) != std::string::npos) {
                static const char* replacement = "\"\\/\b\f\n\r\t";
                raw += replacement[simple.find(e)];
                ++m_pos;
                continue;
            }
            if (e != 'u')
                return fail(u"invalid escape '\\%1' in a string"_s.arg(QChar::fromLatin1(e)), escapeAt);
            ++m_pos;
            int code = 0;
            for (int k = 0; k < 4; ++k) {
                const int d = hexDigit(peek());
                if (d < 0)
                    return fail(u"invalid escape: \\u needs four hexadecimal digits"_s, escapeAt);
                code = code * 16 + d;
                ++m_pos;
            }
            *decoded += QString::fromUtf8(raw).toStdU16String();
            raw.clear();
            decoded->push_back(char16_t(code));
        }
    }

    bool number()
    {
        const qsizetype start = m_pos;
        if (peek() == '-')
            ++m_pos;
        if (peek() == '0') {
            ++m_pos;
            if (peek() >= '0' && peek() <= '9')
                return fail(u"a number must not have a leading zero"_s, start);
        } else if (peek() >= '1' && peek() <= '9') {
            while (peek() >= '0' && peek() <= '9')
                ++m_pos;
        } else {
            return fail(u"a number must start with a digit"_s, start);
        }
        if (peek() == '.') {
            ++m_pos;
            if (!(peek() >= '0' && peek() <= '9'))
                return fail(u"a digit must follow the decimal point (write 1.0, not 1.)"_s, start);
            while (peek() >= '0' && peek() <= '9')
                ++m_pos;
        }
        if (peek() == 'e' || peek() == 'E') {
            ++m_pos;
            if (peek() == '+' || peek() == '-')
                ++m_pos;
            if (!(peek() >= '0' && peek() <= '9'))
                return fail(u"an exponent needs digits"_s, start);
            while (peek() >= '0' && peek() <= '9')
                ++m_pos;
        }
        return true;
    }

    const QByteArray& m_bytes;
    const QString& m_file;
    qsizetype m_pos = 0;
    std::optional<FileError> m_error;
};

} // namespace

std::pair<int, int> textPosition(const QByteArray& bytes, qsizetype offset)
{
    offset = std::clamp<qsizetype>(offset, 0, bytes.size());
    int line = 1;
    qsizetype lineStart = 0;
    for (qsizetype i = 0; i < offset; ++i)
        if (bytes[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    // Characters, not bytes: UTF-8 continuation bytes do not start a column.
    int column = 1;
    for (qsizetype i = lineStart; i < offset; ++i)
        if ((uchar(bytes[i]) & 0xC0) != 0x80)
            ++column;
    return {line, column};
}

std::optional<FileError> checkStrictJson(const QByteArray& bytes, const QString& fileName)
{
    return StrictJsonParser(bytes, fileName).run();
}

} // namespace hc::storage
