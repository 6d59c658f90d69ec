// UTF-8 validation and visible escaping of text from instruments and files.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "accelcal/core/file.hpp"
#include "accelcal/core/text.hpp"

namespace accelcal {
namespace {

// Well-formed and ill-formed sequences from RFC 3629 §4 and the Unicode Standard's Table 3-7.
TEST(Text, Utf8Validation) {
  EXPECT_TRUE(text::is_valid_utf8("plain ASCII"));
  EXPECT_TRUE(text::is_valid_utf8("\xe5\xa4\x87\xe6\xb3\xa8"));  // 备注
  EXPECT_TRUE(text::is_valid_utf8("\xc2\xb5g"));                 // µg
  EXPECT_TRUE(text::is_valid_utf8("\xf0\x9f\x98\x80"));          // U+1F600
  EXPECT_EQ(text::first_invalid_utf8("ab\xff"), 2u);
  EXPECT_EQ(text::first_invalid_utf8("\xc0\xaf"), 0u);          // overlong '/'
  EXPECT_EQ(text::first_invalid_utf8("x\xed\xa0\x80"), 1u);     // a surrogate
  EXPECT_EQ(text::first_invalid_utf8("\xf4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(text::first_invalid_utf8("\xe5\xa4"), 0u);          // cut short
  EXPECT_EQ(text::first_invalid_utf8("\xb1\xb8\xd7\xa2"), 0u);  // 备注 in GBK
}

TEST(Text, PrintableEscapesWhatCannotBeShown) {
  EXPECT_EQ(text::printable("ACME\x1b[31m"), "ACME\\x1b[31m");
  EXPECT_EQ(text::printable("34401A\xff"), "34401A\\xff");
  EXPECT_EQ(text::printable("a\tb\x7f"), "a\\x09b\\x7f");
  EXPECT_EQ(text::printable("a\tb", true), "a\tb");
  EXPECT_EQ(text::printable("\xc2\xb5V"), "\xc2\xb5V");  // valid UTF-8 is kept
  EXPECT_FALSE(text::needs_escaping("K1 \xc2\xb5g"));
  EXPECT_TRUE(text::needs_escaping("\xb1\xb8"));
  EXPECT_TRUE(text::is_valid_utf8(text::printable("\xb1\xb8\xd7\xa2\x01")));
}

// OpenSSL's libcrypto, loaded on first use (decision 0021): SHA-256 of the FIPS 180-2 example
// messages (appendix B.1 "abc", and the empty message's published digest), and Base64 of the
// RFC 4648 section 10 test vectors, padding included, decoded back.
TEST(Text, Sha256AndBase64ByTheLoadedLibrary) {
  EXPECT_EQ(file::sha256_hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(file::sha256_hex(""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, coded] : vectors) {
    EXPECT_EQ(text::base64_encode(plain), coded);
    EXPECT_EQ(text::base64_decode(coded), std::optional<std::string>(plain)) << coded;
  }
  EXPECT_EQ(text::base64_decode("Zm9"), std::nullopt);  // not a whole number of groups
}

// Serial numbers and unit names: NFC (Unicode Standard Annex #15: e + U+0301 composes to
// U+00E9), trimmed of white space including NBSP and U+3000, and refused with a control,
// zero-width or bidirectional character in them.
TEST(Text, NamesAreNormalisedWhereTheyEnter) {
  EXPECT_EQ(text::normalise_name("SN-001").value, "SN-001");
  EXPECT_FALSE(text::normalise_name("SN-001").changed);
  EXPECT_EQ(text::normalise_name("Caf\x65\xcc\x81-7").value, "Caf\xc3\xa9-7");
  EXPECT_TRUE(text::normalise_name("Caf\x65\xcc\x81-7").changed);
  EXPECT_EQ(text::normalise_name(" \xc2\xa0SN 001\t\xe3\x80\x80").value, "SN 001");
  EXPECT_EQ(text::normalise_name("SN\xe2\x80\x8b"
                                 "001")
                .problem,
            "character 3 is U+200B (Cf), which no name may hold");
  EXPECT_EQ(text::normalise_name("SN\x1b"
                                 "001")
                .problem,
            "character 3 is U+001B (Cc), which no name may hold");
  EXPECT_EQ(text::normalise_name("SN\xe2\x80\xae"
                                 "100")
                .problem,
            "character 3 is U+202E (Cf), which no name may hold");
  EXPECT_EQ(text::normalise_name(" \xc2\xa0 ").problem, "it is empty");
  EXPECT_EQ(text::normalise_name("SN\xff").problem, "byte 3 is not UTF-8");
}

// Names that differ only by case, width or white space share a key; others do not.
TEST(Text, LookalikeNamesShareAKey) {
  const std::string key = text::name_key("SN-001");
  EXPECT_EQ(text::name_key("sn-001"), key);
  EXPECT_EQ(text::name_key("\xef\xbc\xb3\xef\xbc\xae-\xef\xbc\x90\xef\xbc\x90\xef\xbc\x91"),
            key);  // full width
  EXPECT_EQ(text::name_key("SN -\xc2\xa0"
                           "001"),
            key);
  EXPECT_NE(text::name_key("SN-002"), key);
  EXPECT_EQ(text::name_key("Caf\x65\xcc\x81"), text::name_key("CAF\xc3\x89"));
}

// "fitt" is one deletion from "fit"; "dbb" one from "db"; "zzzzz" is more than two edits from
// every name. Of names equally near, the first is taken ("cat" -> "bat", before "hat").
TEST(Text, NearestNameWithinTheEditsAllowed) {
  const std::vector<std::string> names{"fit", "db", "design", "demo"};
  EXPECT_EQ(text::nearest_name("fitt", names, 2), "fit");
  EXPECT_EQ(text::nearest_name("dbb", names, 2), "db");
  EXPECT_EQ(text::nearest_name("desing", names, 2), "design");  // two substitutions
  EXPECT_EQ(text::nearest_name("zzzzz", names, 2), "");
  EXPECT_EQ(text::nearest_name("desing", names, 1), "");
  EXPECT_EQ(text::nearest_name("cat", {"bat", "hat"}, 1), "bat");
  EXPECT_EQ(text::nearest_name("", {}, 2), "");
}

// The catalogue and accelcal-full are found from the running program's own directory: here the
// test program's, which holds the test program itself and no "no-such-entry".
TEST(Text, FilesAreFoundBesideTheProgram) {
  std::string tried;
  EXPECT_EQ(file::beside_program({"no-such-entry", "../no-such-entry"}, file::Installed::directory,
                                 &tried),
            "");
  EXPECT_NE(tried.find("no-such-entry, "), std::string::npos) << tried;
  EXPECT_EQ(tried.find("/../"), std::string::npos) << "paths are shown normalised: " << tried;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").filename().string();
  EXPECT_NE(file::beside_program({"no-such-entry", self}, file::Installed::program), "");
  EXPECT_NE(file::beside_program({"."}, file::Installed::directory), "");
  // A directory is "executable" to access(2); it is not a program.
  EXPECT_EQ(file::beside_program({"."}, file::Installed::program), "");
  EXPECT_EQ(file::beside_program({self}, file::Installed::directory), "");
}

}  // namespace
}  // namespace accelcal
