# Writes OUT: the page IN with every local <script src="X"></script> and stylesheet
# <link rel="stylesheet" href="X"> replaced by the file's contents, and the SVG icon as a
# data URL, and so the poster behind autoplay=0's Play button (sumyeon.css): build/web/
# sumyeon-offline.html, one file that runs with the network off (the WASM is already inside
# sumyeon-wasm.js). Run at build time: cmake -DIN=.. -DOUT=.. -DDIR=.. -DPYTHON=..
file(READ ${IN} page)
string(REGEX MATCHALL "<script src=\"[^\"]+\"></script>" scripts "${page}")
foreach(tag ${scripts})
  string(REGEX REPLACE "<script src=\"([^\"]+)\"></script>" "\\1" name "${tag}")
  file(READ ${DIR}/${name} body)
  # NOTE: "</script" inside a script would end the inline element early.
  string(REPLACE "</script" "<\\/script" body "${body}")
  string(REPLACE "${tag}" "<script>/* ${name} */\n${body}\n</script>" page "${page}")
endforeach()
string(REGEX MATCHALL "<link rel=\"stylesheet\" href=\"[^\"]+\">" styles "${page}")
foreach(tag ${styles})
  string(REGEX REPLACE "<link rel=\"stylesheet\" href=\"([^\"]+)\">" "\\1" name "${tag}")
  file(READ ${DIR}/${name} body)
  string(REPLACE "${tag}" "<style>/* ${name} */\n${body}\n</style>" page "${page}")
endforeach()
# NOTE: CMake has no base64 of a binary file; python3 (found for the package) writes it.
execute_process(COMMAND ${PYTHON} -c "import base64,sys; sys.stdout.write(base64.b64encode(open(sys.argv[1],'rb').read()).decode())"
                ${DIR}/poster.jpg OUTPUT_VARIABLE poster RESULT_VARIABLE failed)
if(failed OR poster STREQUAL "")
  message(FATAL_ERROR "inline_page: cannot read ${DIR}/poster.jpg")
endif()
string(REPLACE "url(\"poster.jpg\")" "url(\"data:image/jpeg;base64,${poster}\")" page "${page}")
string(REPLACE "<link rel=\"icon\" href=\"favicon.svg\" type=\"image/svg+xml\">" "" page "${page}")
string(REPLACE "<title>" "<!-- Sumyeon offline: this one file holds the page, its scripts and the WASM core. -->\n  <title>" page "${page}")
file(WRITE ${OUT} "${page}")
