# Hardens the C++ decoders lcm-gen 1.3 writes (run after lcm-gen, once per
# header; cmake -DHEADER=<file> -P harden_decoders.cmake).
#
# lcm-gen's decode trusts the length fields of the bytes it reads:
#   - a string length of 0 or less reaches std::string::assign(p, len - 1),
#     which throws std::length_error (one 90-byte packet aborted sim_process);
#   - an array count is passed to std::vector::resize before anything checks
#     it against the bytes left, so -1 throws and 10^8 allocates gigabytes
#     (and aborts under AddressSanitizer) before the decode fails.
# Both become a plain "cannot decode" (return -1): a string length must be
# >= 1 (it counts the terminating NUL) and an array count must lie in
# [0, bytes left], since every element takes at least one byte. Valid
# messages decode exactly as before. The build fails when a header does not
# have the expected shape, so a changed lcm-gen cannot silently skip this.
cmake_policy(SET CMP0007 NEW)
if(NOT HEADER)
  message(FATAL_ERROR "harden_decoders.cmake: HEADER not set")
endif()
file(READ "${HEADER}" text)
if(text MATCHES "helmsman: decoders hardened")
  return()
endif()

# Fails unless every match of all_regex (what) in the header has the form
# form_regex expects (form): the rewrite below relies on it.
function(require_expected_form all_regex what form_regex form)
  string(REGEX MATCHALL "${all_regex}" all "${text}")
  string(REGEX MATCHALL "${form_regex}" of_form "${text}")
  list(LENGTH all n_all)
  list(LENGTH of_form n_of_form)
  if(NOT n_all EQUAL n_of_form)
    message(FATAL_ERROR "${HEADER}: ${n_all} ${what} but ${n_of_form} ${form}; lcm-gen's output changed, "
                        "update lcmtypes/harden_decoders.cmake")
  endif()
endfunction()

require_expected_form("\\.assign\\(\\(\\(const char\\*\\)buf\\)" "string decodes"
                      "if\\(__[A-Za-z0-9_]+_len__ > maxlen - pos\\) return -1" "length checks of the expected form")
string(REGEX REPLACE "if\\(__([A-Za-z0-9_]+)_len__ > maxlen - pos\\) return -1;"
       "if(__\\1_len__ < 1 || __\\1_len__ > maxlen - pos) return -1;" text "${text}")

require_expected_form("resize\\(" "resize calls" "this->[A-Za-z0-9_]+\\.resize\\(this->[A-Za-z0-9_]+\\)"
                      "of the form this->a.resize(this->n)")
string(REGEX REPLACE "([ ]*)this->([A-Za-z0-9_]+)\\.resize\\(this->([A-Za-z0-9_]+)\\);"
       "\\1if(this->\\3 < 0 || this->\\3 > maxlen - pos) return -1;\n\\1this->\\2.resize(this->\\3);" text "${text}")

file(WRITE "${HEADER}" "// helmsman: decoders hardened by lcmtypes/harden_decoders.cmake\n${text}")
