// Strings that YAML would misread if a writer put them in unquoted: spaces, a colon, a '#',
// quotes, a leading '-' and YAML's other indicators, words that read as null, true or a number,
// blanks at either end, control characters. Every string a writer puts in a YAML file must read
// back as it was (the writers use YAML::Emitter).
#pragma once

#include <string>
#include <vector>

namespace test_support {

inline const std::vector<std::string> kYamlHostileStrings{"my rcss server",
                                                          "rcss: server",
                                                          "rcss #1",
                                                          "\"quoted\" 'server'",
                                                          "- dash",
                                                          "-x",
                                                          "a: b # c",
                                                          "[flow]",
                                                          "{map: 1}",
                                                          "&anchor",
                                                          "*alias",
                                                          "!tag",
                                                          "| block",
                                                          "> folded",
                                                          "%directive",
                                                          "@at",
                                                          "`tick`",
                                                          " leading blank",
                                                          "trailing blank ",
                                                          "null",
                                                          "~",
                                                          "true",
                                                          "007",
                                                          "tab\there",
                                                          "new\nline",
                                                          "back\\slash",
                                                          "\xc3\xbc\xc3\xb1\xc3\xad",
                                                          "? key",
                                                          "key:",
                                                          "ends with #",
                                                          "'",
                                                          "\"",
                                                          ":",
                                                          "-",
                                                          "#"};

}  // namespace test_support
