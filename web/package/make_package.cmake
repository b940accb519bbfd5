# Writes the npm package folder PKG and the course-site zip DIST/sumyeon-web-VERSION.zip from
# the web build WEB (web/package/package.cmake runs it; web/package/README.md, "For the
# project"). VERSION is the CMake project's, the one version: package.json, the zip's name and
# its HOW-TO.txt take it from here. SRC is web/package, CHANGELOG web/CHANGELOG.md, PYTHON
# python3 (make_zip.py).

set(SUMYEON_VERSION ${VERSION})  # what @SUMYEON_VERSION@ in package.json.in and HOW-TO.txt becomes

# What a page needs, in the package and the zip alike.
set(runtime sumyeon-wasm.js sumyeon.js sumyeon.mjs sumyeon-auto.js section_plot.js dispersion.js
  panel.js page_options.js embed.html embed.js style.css sumyeon.css poster.jpg favicon.svg sumyeon-offline.html)
set(types sumyeon.d.ts sumyeon.d.mts sumyeon-auto.d.ts)
# The zip adds the playground and the lecture page.
set(pages index.html main.js lecture.html lecture.js lecture.css lecture_waves.js)

# The licences of what the WebAssembly core is built from, as Debian ships them (the packages
# scripts/setup.sh installs): GLM, stb, tinyobjloader, tinygltf, nlohmann/json, and emscripten
# (its runtime, libc++ and musl are linked in).
set(licensed libglm-dev libstb-dev libtinyobjloader-dev libtinygltf-dev nlohmann-json3-dev emscripten)
set(licences "Sumyeon ${VERSION}: licences of the third-party code in sumyeon-wasm.js and sumyeon-offline.html\n")
string(APPEND licences "(the Debian packages it is built from; each section is that package's copyright file).\n")
foreach(package ${licensed})
  set(file /usr/share/doc/${package}/copyright)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "package: ${file} is missing; install ${package} (bash scripts/setup.sh)")
  endif()
  file(READ ${file} text)
  string(APPEND licences "\n==== ${package} (${file}) ====\n\n${text}")
endforeach()

# The package folder: written afresh, so a file dropped from the lists leaves it.
file(REMOVE_RECURSE ${PKG})
file(MAKE_DIRECTORY ${PKG})
foreach(name ${runtime})
  file(COPY ${WEB}/${name} DESTINATION ${PKG})
endforeach()
foreach(name ${types} README.md)
  file(COPY ${SRC}/${name} DESTINATION ${PKG})
endforeach()
file(COPY ${CHANGELOG} DESTINATION ${PKG})
file(WRITE ${PKG}/THIRD-PARTY-LICENSES.txt "${licences}")
# package.json's "files": the lists above, so a file added there is packed.
set(quoted "")
foreach(name ${runtime} ${types} CHANGELOG.md THIRD-PARTY-LICENSES.txt)
  list(APPEND quoted "\"${name}\"")
endforeach()
string(JOIN ",\n    " SUMYEON_PACKAGE_FILES ${quoted})
set(SUMYEON_PACKAGE_FILES "[\n    ${SUMYEON_PACKAGE_FILES}\n  ]")
configure_file(${SRC}/package.json.in ${PKG}/package.json @ONLY)

# The zip: one folder, sumyeon-web-VERSION/, for a course site's file area.
set(name sumyeon-web-${VERSION})
set(stage ${DIST}/${name})
file(REMOVE_RECURSE ${stage})
file(MAKE_DIRECTORY ${stage})
foreach(file ${runtime} ${pages})
  file(COPY ${WEB}/${file} DESTINATION ${stage})
endforeach()
file(COPY ${CHANGELOG} DESTINATION ${stage})
file(WRITE ${stage}/THIRD-PARTY-LICENSES.txt "${licences}")
configure_file(${SRC}/HOW-TO.txt ${stage}/HOW-TO.txt @ONLY)
file(GLOB old ${DIST}/sumyeon-web-*.zip)
if(old)
  file(REMOVE ${old})
endif()
set(members "")
foreach(file ${runtime} ${pages} CHANGELOG.md THIRD-PARTY-LICENSES.txt HOW-TO.txt)
  list(APPEND members ${name}/${file})
endforeach()
# NOTE: make_zip.py, not cmake -E tar (which stores each file's access and change times): the
# same build gives the same bytes; python3 is there wherever emscripten is.
execute_process(COMMAND ${PYTHON} ${SRC}/make_zip.py ${name}.zip ${DIST} ${members}
  WORKING_DIRECTORY ${DIST} RESULT_VARIABLE failed)
if(failed)
  message(FATAL_ERROR "package: writing ${DIST}/${name}.zip failed")
endif()
file(REMOVE_RECURSE ${stage})
