#include "explorer/ExpansionResult.h"

namespace mex {

const char* statusName(ExpansionResult::Status s) {
    switch (s) {
        case ExpansionResult::Status::Found:
            return "found";
        case ExpansionResult::Status::NoneNew:
            return "no new minima";
        case ExpansionResult::Status::Infeasible:
            return "infeasible so far";
        case ExpansionResult::Status::Cancelled:
            return "cancelled";
        case ExpansionResult::Status::TopLevel:
            return "top level";
        case ExpansionResult::Status::Invalid:
            return "invalid";
    }
    return "?";
}

}  // namespace mex
