# cmake -DINPUT=page.html -DOUTPUT=page.cpp -DFUNCTION=viewer_page [-DNAMESPACE=volren] -P EmbedText.cmake
# Writes a C++ source whose function NAMESPACE::FUNCTION() returns the file's text, so a
# program can serve it without reading any file at run time.
if(NOT NAMESPACE)
  set(NAMESPACE volren)
endif()
file(READ "${INPUT}" text)
set(delimiter "embedded_text")
string(FIND "${text}" ")${delimiter}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT}: holds the raw-string delimiter )${delimiter}\"")
endif()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT} by EmbedText.cmake; do not edit.\n"
  "#include <string_view>\n\nnamespace ${NAMESPACE} {\n\n"
  "std::string_view ${FUNCTION}() {\n"
  "  static constexpr std::string_view text = R\"${delimiter}(${text})${delimiter}\";\n"
  "  return text;\n}\n\n}  // namespace ${NAMESPACE}\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
