# Writes OUT, a C++ source defining `extern const std::string_view NAME` with the bytes of IN.
file(READ ${IN} content HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${content}")
file(WRITE ${OUT} "#include <string_view>\nnamespace embedded {\nstatic const char data_[] = {${bytes} '\\0'};\nextern const std::string_view ${NAME};\nconst std::string_view ${NAME}(data_, sizeof(data_) - 1);\n}\n")
