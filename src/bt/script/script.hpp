#pragma once
// The expression language of Script, ScriptCondition and the pre/post-condition attributes.
#include "bt/script/environment.hpp"
#include "bt/script/program.hpp"
#include "bt/script/script_error.hpp"
#include "bt/script/value.hpp"
