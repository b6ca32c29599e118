# cmake -DINPUT=page.html -DOUTPUT=page.cpp -DFUNCTION=viewer_page -P EmbedText.cmake
# Writes a C++ source whose function returns the file's text, so a program
# can serve it without reading any file at run time.
file(READ "${INPUT}" text)
set(delimiter "embedded_text")
string(FIND "${text}" ")${delimiter}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT}: holds the raw-string delimiter )${delimiter}\"")
endif()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT} by EmbedText.cmake; do not edit.\n"
  "#include <string_view>\n\nnamespace volren {\n\n"
  "std::string_view ${FUNCTION}() {\n"
  "  static constexpr std::string_view text = R\"${delimiter}(${text})${delimiter}\";\n"
  "  return text;\n}\n\n}  // namespace volren\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
