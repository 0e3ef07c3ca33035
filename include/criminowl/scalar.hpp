// The scalar types the mirrors are templates on: float, double, criminowl::half and
// criminowl::bound::Interval (the GLSL precision envelope), with GLM.
// Every mirror header includes this (not <glm/glm.hpp> alone), so that GLM's functions on half
// and on Interval (criminowl/half.hpp, criminowl/bound.hpp) are declared before any mirror
// template that calls them.
#pragma once

#include <glm/glm.hpp>

#include "criminowl/half.hpp"
#include "criminowl/bound.hpp"
