# klopfdog web: the study online (docs/web.md). Boost.Beast (libboost-dev) serves HTTP and
# WebSockets, nlohmann-json reads and writes the messages, OpenCV encodes the pictures.
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

file(GLOB KLOPFDOG_WEB_PAGES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pages/*)
set(KLOPFDOG_WEB_PAGES_CPP ${CMAKE_CURRENT_BINARY_DIR}/web_pages.cpp)
add_custom_command(
  OUTPUT ${KLOPFDOG_WEB_PAGES_CPP}
  COMMAND ${CMAKE_COMMAND} -DPAGES_DIR=${CMAKE_CURRENT_SOURCE_DIR}/pages -DHEAD=${CMAKE_CURRENT_SOURCE_DIR}/page_head.html
          -DOUT=${KLOPFDOG_WEB_PAGES_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_pages.cmake
  DEPENDS ${KLOPFDOG_WEB_PAGES} ${CMAKE_CURRENT_SOURCE_DIR}/page_head.html ${CMAKE_CURRENT_SOURCE_DIR}/embed_pages.cmake
  COMMENT "Building the web pages into klopfdog web")

klopfdog_command(web main.cpp web_server.cpp participant_session.cpp dog_watch.cpp invite_book.cpp tar_writer.cpp pages.cpp
                 ${KLOPFDOG_WEB_PAGES_CPP})
target_include_directories(klopfdog-web PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(klopfdog-web PRIVATE klopfdog_study_sim klopfdog_brain_config klopfdog_cli Boost::headers
                                           nlohmann_json::nlohmann_json Threads::Threads klopfdog::opencv)
target_compile_definitions(klopfdog-web PRIVATE KLOPFDOG_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config"
                                                KLOPFDOG_VERSION="${KLOPFDOG_VERSION}")
add_dependencies(klopfdog-web klopfdog-study-report)
