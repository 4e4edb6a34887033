// The message of the InputError that a call throws, or "" when it throws
// none: shared by the tests of the tools' refusals.
#ifndef RUNWAYDEM_TESTS_INPUT_ERROR_H
#define RUNWAYDEM_TESTS_INPUT_ERROR_H

#include "table.h"

#include <string>

template <class F> std::string error_of(F f)
{
  try {
    f();
  } catch (const runwaydem::post::InputError &e) {
    return e.what();
  }
  return "";
}

#endif
