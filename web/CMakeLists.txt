# The playground page: build/web/index.html with its scripts and styles beside
# sumyeon-wasm.js (src/app), copied at build time so an edit needs no reconfigure.
set(page_files index.html main.js favicon.svg section_plot.js dispersion.js style.css sumyeon.css poster.jpg bench.html bench.js
  embed.html embed.js page_options.js lecture.html lecture.js lecture.css lecture_waves.js)
set(copied "")
foreach(file ${page_files})
  set(out ${CMAKE_BINARY_DIR}/${file})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${file} ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file} VERBATIM)
  list(APPEND copied ${out})
endforeach()
# build/web/panel.js: the panel's words (panel_text.js), the panel (panel.js, panel_intensity.js, panel_readouts.js), then the live region
# (narrator.js) and the wave lab's top view (lab_view.js, by keyboard lab_view_keys.js) and the wave meter (wave_meter.js), one script, so a page loads the panel with one tag as it always has.
set(panel_out ${CMAKE_BINARY_DIR}/panel.js)
add_custom_command(OUTPUT ${panel_out}
  COMMAND ${CMAKE_COMMAND} -DOUT=${panel_out} -DPARTS=${CMAKE_CURRENT_SOURCE_DIR}/panel_text.js|${CMAKE_CURRENT_SOURCE_DIR}/panel.js|${CMAKE_CURRENT_SOURCE_DIR}/panel_intensity.js|${CMAKE_CURRENT_SOURCE_DIR}/panel_readouts.js|${CMAKE_CURRENT_SOURCE_DIR}/narrator.js|${CMAKE_CURRENT_SOURCE_DIR}/lab_view.js|${CMAKE_CURRENT_SOURCE_DIR}/lab_view_keys.js|${CMAKE_CURRENT_SOURCE_DIR}/wave_meter.js
          -P ${CMAKE_CURRENT_SOURCE_DIR}/concat.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/panel_text.js ${CMAKE_CURRENT_SOURCE_DIR}/panel.js ${CMAKE_CURRENT_SOURCE_DIR}/panel_intensity.js ${CMAKE_CURRENT_SOURCE_DIR}/panel_readouts.js ${CMAKE_CURRENT_SOURCE_DIR}/narrator.js ${CMAKE_CURRENT_SOURCE_DIR}/lab_view.js ${CMAKE_CURRENT_SOURCE_DIR}/lab_view_keys.js ${CMAKE_CURRENT_SOURCE_DIR}/wave_meter.js
          ${CMAKE_CURRENT_SOURCE_DIR}/concat.cmake VERBATIM)
list(APPEND copied ${panel_out})
# build/web/sumyeon-auto.js and sumyeon.mjs: the entry pages' options (page_options.js, which
# index.html and embed.html load with their own tag) then the script, so each stays one file.
foreach(entry sumyeon-auto.js sumyeon.mjs)
  set(entry_out ${CMAKE_BINARY_DIR}/${entry})
  add_custom_command(OUTPUT ${entry_out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${entry_out} -DPARTS=${CMAKE_CURRENT_SOURCE_DIR}/page_options.js|${CMAKE_CURRENT_SOURCE_DIR}/${entry}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/concat.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page_options.js ${CMAKE_CURRENT_SOURCE_DIR}/${entry} ${CMAKE_CURRENT_SOURCE_DIR}/concat.cmake VERBATIM)
  list(APPEND copied ${entry_out})
endforeach()
# build/web/sumyeon.js, the JS API as one classic script (file:// loads no modules), from its
# parts in order (web/sumyeon_values.js opens the one function scope, sumyeon_playground.js
# closes it), with the project's version in place of @SUMYEON_VERSION@.
set(api_parts values registry adaptive input lab probes intensity mesh_worker playground)
set(api_files "")
foreach(part ${api_parts})
  list(APPEND api_files ${CMAKE_CURRENT_SOURCE_DIR}/sumyeon_${part}.js)
endforeach()
string(REPLACE ";" "|" api_list "${api_files}")
set(api_out ${CMAKE_BINARY_DIR}/sumyeon.js)
add_custom_command(OUTPUT ${api_out}
  COMMAND ${CMAKE_COMMAND} -DOUT=${api_out} "-DPARTS=${api_list}" -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/concat.cmake
  DEPENDS ${api_files} ${CMAKE_CURRENT_SOURCE_DIR}/concat.cmake VERBATIM)
list(APPEND copied ${api_out})
# build/web/sumyeon-offline.html: index.html with its scripts and styles inside, one file to
# download that runs with the network off.
set(offline ${CMAKE_BINARY_DIR}/sumyeon-offline.html)
find_program(SUMYEON_PYTHON3 python3 REQUIRED)
add_custom_command(OUTPUT ${offline}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_BINARY_DIR}/index.html -DOUT=${offline} -DDIR=${CMAKE_BINARY_DIR} -DPYTHON=${SUMYEON_PYTHON3}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/inline_page.cmake
  DEPENDS ${copied} sumyeon-wasm ${CMAKE_CURRENT_SOURCE_DIR}/inline_page.cmake VERBATIM)
add_custom_target(web_page ALL DEPENDS ${copied} sumyeon-wasm ${offline})
# build/package (the npm package) and build/dist/sumyeon-web-<version>.zip (web/package/).
include(package/package.cmake)
