// The scalar types the mirrors are templates on: float, double and criminowl::half, with GLM.
// Every mirror header includes this (not <glm/glm.hpp> alone), so that GLM's functions on half
// (criminowl/half.hpp) are declared before any mirror template that calls them.
#pragma once

#include <glm/glm.hpp>

#include "criminowl/half.hpp"
