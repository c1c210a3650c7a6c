// SPDX-License-Identifier: Apache-2.0
// Portable cv::FileStorage documents (see storage_document.hpp and doc/file-formats.md).
#include "storage_document.hpp"

#include <cctype>
#include <stdexcept>
#include <vector>

namespace omnicalib {

namespace {

//! Plain scalars that a YAML 1.1 reader (PyYAML) resolves to a boolean or null, not a string.
bool isYaml11BooleanOrNull(const std::string& token) {
    std::string t;
    for (char c : token) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* w : {"y", "n", "yes", "no", "true", "false", "on", "off", "null", "~"})
        if (t == w) return true;
    return false;
}

/** Copies the double-quoted string starting at in[i] (the opening quote) to @p out, with the
    escape \' (written by cv::FileStorage, valid neither in YAML nor in JSON) replaced by '.
    Returns the index after the closing quote. */
size_t copyQuoted(const std::string& in, size_t i, std::string& out) {
    out += in[i++];
    while (i < in.size()) {
        const char c = in[i];
        if (c == '\\' && i + 1 < in.size()) {
            if (in[i + 1] == '\'') {
                out += '\'';
            } else {
                out += c;
                out += in[i + 1];
            }
            i += 2;
            continue;
        }
        out += c;
        ++i;
        if (c == '"') break;
    }
    return i;
}

size_t copyToLineEnd(const std::string& in, size_t i, std::string& out) {
    const size_t end = in.find('\n', i);
    const size_t stop = end == std::string::npos ? in.size() : end;
    out.append(in, i, stop - i);
    return stop;
}

void trimTrailingSpaces(std::string& s) {
    while (!s.empty() && s.back() == ' ') s.pop_back();
}

/** cv::FileStorage YAML -> portable YAML. The input is what cv::FileStorage writes: block maps
    and sequences, flow sequences and flow maps (possibly over several lines), plain or
    double-quoted scalars, `key:` at the start of a line, `!!opencv-matrix` tags. */
std::string portableYaml(const std::string& in) {
    std::string out;
    out.reserve(in.size() + in.size() / 16);
    std::vector<char> flow;  // the open '[' and '{'
    size_t i = 0;
    const std::string directive = "%YAML:1.0";
    if (in.compare(0, directive.size(), directive) == 0) {
        out += "%YAML 1.2";
        i = directive.size();
    }
    while (i < in.size()) {
        const char c = in[i];
        if (c == '"') {
            i = copyQuoted(in, i, out);
            continue;
        }
        if (c == '#' || (c == '%' && (i == 0 || in[i - 1] == '\n'))) {
            i = copyToLineEnd(in, i, out);
            continue;
        }
        if (c == '[' || c == '{') {
            flow.push_back(c);
            out += c;
            ++i;
            continue;
        }
        if (c == ']' || c == '}') {
            if (!flow.empty()) flow.pop_back();
            out += c;
            ++i;
            continue;
        }
        if (c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == ',') {
            out += c;
            ++i;
            continue;
        }
        const bool atEnd = i + 1 >= in.size();
        if (c == '-' && flow.empty() && (atEnd || in[i + 1] == ' ' || in[i + 1] == '\n')) {
            out += c;  // a block sequence entry
            ++i;
            continue;
        }
        if (c == '!' && !atEnd && in[i + 1] == '!') {
            size_t j = i;
            while (j < in.size() && in[j] != ' ' && in[j] != '\n') ++j;
            const std::string tag = in.substr(i, j - i);
            if (tag != "!!opencv-matrix")
                throw std::logic_error("cannot write the YAML tag '" + tag + "' portably");
            trimTrailingSpaces(out);  // "H_c: !!opencv-matrix" -> "H_c:"
            i = j;
            continue;
        }
        // A plain scalar: a key (ends at ':' + space or line end; any ':' inside a flow map)
        // or a value (ends at the line end, or in a flow collection at ',', ']' or '}').
        const bool inFlowMap = !flow.empty() && flow.back() == '{';
        size_t j = i;
        bool key = false;
        for (; j < in.size(); ++j) {
            const char d = in[j];
            if (d == '\n' || (!flow.empty() && (d == ',' || d == ']' || d == '}'))) break;
            if (d == ':' && (inFlowMap || j + 1 >= in.size() || in[j + 1] == ' ' ||
                             in[j + 1] == '\n' || in[j + 1] == '\r')) {
                key = true;
                break;
            }
        }
        std::string token = in.substr(i, j - i);
        size_t spaces = 0;
        while (!token.empty() && token.back() == ' ') {
            token.pop_back();
            ++spaces;
        }
        if (key) {
            if (isYaml11BooleanOrNull(token))
                throw std::logic_error("the key '" + token +
                                       "' reads as a boolean or null in YAML 1.1");
            out += token;
            out.append(spaces, ' ');
            out += ':';
            i = j + 1;
            // Flow-map entries as cv::FileStorage writes them, "image:\"a.png\"", are one
            // plain scalar to a YAML reader: the space makes them key and value.
            if (inFlowMap && i < in.size() && in[i] != ' ' && in[i] != '\n') out += ' ';
            continue;
        }
        if (isYaml11BooleanOrNull(token))
            out += "\"" + token + "\"";
        else if (token == ".Nan")
            out += ".nan";
        else
            out += token;
        out.append(spaces, ' ');
        i = j;
    }
    return out;
}

//! cv::FileStorage JSON -> standard JSON.
std::string portableJson(const std::string& in) {
    std::string out;
    out.reserve(in.size());
    size_t i = 0;
    while (i < in.size()) {
        const char c = in[i];
        if (c == '"') {
            i = copyQuoted(in, i, out);
            continue;
        }
        const bool startsNonFinite =
            c == '.' || (c == '-' && i + 1 < in.size() && in[i + 1] == '.');
        if (!startsNonFinite) {
            out += c;
            ++i;
            continue;
        }
        size_t j = i;
        while (j < in.size() && in[j] != ',' && in[j] != '\n' && in[j] != ' ' && in[j] != ']' &&
               in[j] != '}')
            ++j;
        const std::string token = in.substr(i, j - i);
        if (token == ".Nan")
            out += "\"nan\"";
        else if (token == ".Inf")
            out += "\"inf\"";
        else if (token == "-.Inf")
            out += "\"-inf\"";
        else
            out += token;
        i = j;
    }
    return out;
}

}  // namespace

int storageFormatFor(const std::string& path) {
    const auto endsWith = [&](const char* s) {
        const std::string e(s);
        if (path.size() < e.size()) return false;
        for (size_t k = 0; k < e.size(); ++k)
            if (std::tolower(static_cast<unsigned char>(path[path.size() - e.size() + k])) != e[k])
                return false;
        return true;
    };
    if (endsWith(".json")) return cv::FileStorage::FORMAT_JSON;
    if (endsWith(".xml")) return cv::FileStorage::FORMAT_XML;
    return cv::FileStorage::FORMAT_YAML;
}

std::string portableStorageText(const std::string& text, int format) {
    std::string out = text;
    if (format == cv::FileStorage::FORMAT_YAML) out = portableYaml(text);
    if (format == cv::FileStorage::FORMAT_JSON) out = portableJson(text);
    // cv::FileStorage::releaseAndGetString() drops the final line break of the file it writes.
    if (!out.empty() && out.back() != '\n') out += '\n';
    // What cv::FileStorage wrote, it must still read.
    bool readable = false;
    try {
        cv::FileStorage check(out, cv::FileStorage::READ | cv::FileStorage::MEMORY);
        readable = check.isOpened();
    } catch (const cv::Exception&) {
        readable = false;
    }
    if (!readable) throw std::logic_error("the portable document is not readable by FileStorage");
    return out;
}

std::string storageDocument(int format, const std::function<void(cv::FileStorage&)>& body) {
    const char* name = format == cv::FileStorage::FORMAT_JSON  ? ".json"
                       : format == cv::FileStorage::FORMAT_XML ? ".xml"
                                                               : ".yml";
    cv::FileStorage fs(name, cv::FileStorage::WRITE | cv::FileStorage::MEMORY | format);
    if (!fs.isOpened()) throw std::logic_error("cv::FileStorage cannot write to memory");
    body(fs);
    return portableStorageText(fs.releaseAndGetString(), format);
}

}  // namespace omnicalib
