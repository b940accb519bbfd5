# The npm package (build/package, `npm pack ./build/package`) and the course-site zip
# (build/dist/sumyeon-web-<version>.zip), made from this build's page files after every
# change (web/package/README.md, "For the project"). Included by web/CMakeLists.txt.
get_filename_component(sumyeon_build_root ${CMAKE_BINARY_DIR} DIRECTORY)
set(SUMYEON_PACKAGE_DIR ${sumyeon_build_root}/package CACHE PATH "the npm package folder")
set(SUMYEON_DIST_DIR ${sumyeon_build_root}/dist CACHE PATH "the folder of the course-site zip")
find_program(SUMYEON_PYTHON3 python3 REQUIRED)
set(package_src ${CMAKE_CURRENT_SOURCE_DIR}/package)
set(package_inputs ${package_src}/make_package.cmake ${package_src}/package.json.in ${package_src}/README.md
  ${package_src}/HOW-TO.txt ${package_src}/make_zip.py ${package_src}/sumyeon.d.ts ${package_src}/sumyeon.d.mts ${package_src}/sumyeon-auto.d.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/CHANGELOG.md)
set(package_zip ${SUMYEON_DIST_DIR}/sumyeon-web-${PROJECT_VERSION}.zip)
add_custom_command(OUTPUT ${SUMYEON_PACKAGE_DIR}/package.json ${package_zip}
  COMMAND ${CMAKE_COMMAND} -DWEB=${CMAKE_BINARY_DIR} -DSRC=${package_src} -DCHANGELOG=${CMAKE_CURRENT_SOURCE_DIR}/CHANGELOG.md
          -DPKG=${SUMYEON_PACKAGE_DIR} -DDIST=${SUMYEON_DIST_DIR} -DVERSION=${PROJECT_VERSION} -DPYTHON=${SUMYEON_PYTHON3}
          -P ${package_src}/make_package.cmake
  DEPENDS ${copied} ${offline} sumyeon-wasm ${package_inputs} VERBATIM)
add_custom_target(web_package ALL DEPENDS ${SUMYEON_PACKAGE_DIR}/package.json ${package_zip})
