#include "XmlTagScanner.h"

#include "wvc/core/Error.h"

#include <algorithm>
#include <cstring>
#include <fstream>

namespace wvc {

namespace {

constexpr std::size_t kChunkBytes = 1 << 20;
constexpr std::size_t kMaxTagBytes = 64 << 10;

/// @brief The byte-by-byte state of the scan: outside markup, in a tag, a comment or CDATA.
class TagStateMachine {
public:
    TagStateMachine(const std::string& fileName, const std::vector<std::string>& names,
                    const std::string& last)
        : fileName_(fileName), names_(names), last_(last) {}

    /// Feeds byte `ch` at file offset `at`; false once the tag named `last` has ended.
    bool feed(char ch, std::uint64_t at) {
        switch (state_) {
        case State::Text:
            if (ch == '<') {
                state_ = State::Tag;
                tag_ = "<";
                quote_ = 0;
            }
            return true;
        case State::Comment:
            return skipUntil(ch, "-->");
        case State::CData:
            return skipUntil(ch, "]]>");
        case State::Tag:
            return feedTag(ch, at);
        }
        return true;
    }

    /// Whether the scan is outside markup, where only a '<' changes anything.
    bool inText() const { return state_ == State::Text; }

    std::vector<ScannedXmlTag> tags;

private:
    enum class State { Text, Tag, Comment, CData };

    bool skipUntil(char ch, const char* end) {
        tail_ = (tail_ + ch).substr(tail_.size() + 1 >= 3 ? tail_.size() + 1 - 3 : 0);
        if (tail_ == end) {
            state_ = State::Text;
            tail_.clear();
        }
        return true;
    }

    bool feedTag(char ch, std::uint64_t at) {
        tag_ += ch;
        if (tag_.size() > kMaxTagBytes)
            throw InputError(fileName_ + " has an XML tag longer than 64 KiB");
        if (tag_ == "<!--" || tag_ == "<![CDATA[") {
            state_ = tag_ == "<!--" ? State::Comment : State::CData;
            tail_.clear();
            return true;
        }
        if (quote_ != 0) {
            if (ch == quote_)
                quote_ = 0;
            return true;
        }
        if (ch == '"' || ch == '\'') {
            quote_ = ch;
            return true;
        }
        if (ch != '>')
            return true;
        if (tag_.compare(0, 2, "<!") == 0) // a document type: its entities would change values
            throw InputError(fileName_ + " has an XML document type declaration, which VTK "
                                         "files do not have");
        state_ = State::Text;
        const auto nameEnd = tag_.find_first_of(" \t\r\n/>", 1);
        const std::string name = tag_.substr(1, nameEnd - 1);
        if (std::find(names_.begin(), names_.end(), name) == names_.end())
            return true;
        tags.push_back({name, tag_, at + 1});
        return name != last_;
    }

    const std::string& fileName_;
    const std::vector<std::string>& names_;
    const std::string& last_;
    State state_ = State::Text;
    std::string tag_, tail_;
    char quote_ = 0;
};

} // namespace

std::vector<ScannedXmlTag> scanXmlStartTags(const std::string& path, const std::string& name,
                                            const std::vector<std::string>& names,
                                            const std::string& last) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(name + " cannot be read");
    TagStateMachine machine(name, names, last);
    std::vector<char> chunk(kChunkBytes);
    std::uint64_t offset = 0;
    while (in) {
        in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
        const auto got = static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0));
        for (std::size_t i = 0; i < got; ++i) {
            if (machine.inText()) {
                const void* open = std::memchr(chunk.data() + i, '<', got - i);
                if (!open)
                    break;
                i = std::size_t(static_cast<const char*>(open) - chunk.data());
            }
            if (!machine.feed(chunk[i], offset + i))
                return std::move(machine.tags);
        }
        offset += got;
    }
    return std::move(machine.tags);
}

} // namespace wvc
