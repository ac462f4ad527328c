# Writes OUT, a C++ source holding every file of PAGES_DIR (the web pages) as a raw string
# literal, so that `klopfdog web` serves exactly this set and reads nothing from disk. Raw
# strings compile in a moment (1.6 s) where byte arrays of the same 40 KB took minutes and
# 1.6 GB. The pages are text: a file with a NUL would be cut there.
file(GLOB pages RELATIVE ${PAGES_DIR} ${PAGES_DIR}/*)
list(SORT pages)
set(delimiter "klopfdog_page")
set(table "")
# A page that opens with {{head title="..." script="..."}} gets HEAD (page_head.html) there,
# with its title and its own script filled in: the pages' heads are one text, not one a page.
file(READ ${HEAD} head)
foreach(page IN LISTS pages)
  file(READ ${PAGES_DIR}/${page} text)
  if(text MATCHES "^{{head title=\"([^\"]*)\" script=\"([^\"]*)\"}}\n")
    string(LENGTH "${CMAKE_MATCH_0}" opening)
    string(SUBSTRING "${text}" ${opening} -1 text)
    string(REPLACE "{{title}}" "${CMAKE_MATCH_1}" page_head "${head}")
    string(REPLACE "{{script}}" "${CMAKE_MATCH_2}" page_head "${page_head}")
    string(PREPEND text "${page_head}")
  elseif(text MATCHES "^{{head")
    message(FATAL_ERROR "${PAGES_DIR}/${page}: its first line is not {{head title=\"...\" script=\"...\"}}")
  endif()
  string(FIND "${text}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${PAGES_DIR}/${page} holds )${delimiter}\", which ends the raw string it is built into")
  endif()
  string(APPEND table "    {\"${page}\", R\"${delimiter}(${text})${delimiter}\"},\n")
endforeach()
file(WRITE ${OUT}.tmp "// Generated from tools/web/pages by embed_pages.cmake: do not edit.\n#include \"pages.hpp\"\n\nnamespace klopfdog::web {\n\nconst std::vector<PageFile>& page_files() {\n  static const std::vector<PageFile> files{\n${table}  };\n  return files;\n}\n\n}  // namespace klopfdog::web\n")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
