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

const char* stopName(ExpansionResult::Stop s) {
    switch (s) {
        case ExpansionResult::Stop::Budget:
            return "budget";
        case ExpansionResult::Stop::Saturated:
            return "saturated";
        case ExpansionResult::Stop::Settled:
            return "settled";
        case ExpansionResult::Stop::Enough:
            return "enough minima";
        case ExpansionResult::Stop::SampleCap:
            return "sample cap";
        case ExpansionResult::Stop::TimeCap:
            return "time cap";
        case ExpansionResult::Stop::Cancelled:
            return "cancelled";
    }
    return "?";
}

}  // namespace mex
