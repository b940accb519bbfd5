# Writes OUT: the page IN with every local <script src="X"></script> and stylesheet
# <link rel="stylesheet" href="X"> replaced by the file's contents, and the SVG icon as a
# data URL: build/web/sumyeon-offline.html, one file that runs with the network off (the
# WASM is already inside sumyeon-wasm.js). Run at build time: cmake -DIN=.. -DOUT=.. -DDIR=..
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
string(REPLACE "<link rel=\"icon\" href=\"favicon.svg\" type=\"image/svg+xml\">" "" page "${page}")
string(REPLACE "<title>" "<!-- Sumyeon offline: this one file holds the page, its scripts and the WASM core. -->\n  <title>" page "${page}")
file(WRITE ${OUT} "${page}")
