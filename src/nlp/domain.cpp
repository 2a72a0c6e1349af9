#include "cottl/nlp/domain.hpp"
