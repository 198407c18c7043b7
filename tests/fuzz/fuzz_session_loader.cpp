// libFuzzer target: the session loader must turn any bytes into a Session or
// a LoadError, never a crash, a hang or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/Session.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const mex::Session s = mex::sessionFromJson(text, "fuzz.json");
        (void)mex::sessionToJson(s);
    } catch (const mex::LoadError&) {
    }
    return 0;
}
