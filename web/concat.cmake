# Writes OUT: the files PARTS ("a|b|..."), one after the other, with VERSION (when given) in
# place of @SUMYEON_VERSION@.
string(REPLACE "|" ";" parts "${PARTS}")
file(WRITE ${OUT} "")
foreach(part ${parts})
  file(READ ${part} body)
  if(DEFINED VERSION)
    string(REPLACE "@SUMYEON_VERSION@" "${VERSION}" body "${body}")
  endif()
  file(APPEND ${OUT} "${body}")
endforeach()
