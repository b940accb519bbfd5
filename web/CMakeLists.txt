# The playground page: build/web/index.html with its scripts and styles beside
# sumyeon-wasm.js (src/app), copied at build time so an edit needs no reconfigure.
set(page_files index.html sumyeon.js panel.js section_plot.js dispersion.js style.css bench.html bench.js)
set(copied "")
foreach(file ${page_files})
  set(out ${CMAKE_BINARY_DIR}/${file})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${file} ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file} VERBATIM)
  list(APPEND copied ${out})
endforeach()
add_custom_target(web_page ALL DEPENDS ${copied} sumyeon-wasm)
