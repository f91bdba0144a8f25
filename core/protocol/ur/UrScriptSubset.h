// SPDX-License-Identifier: Apache-2.0
// The URScript subset SnapID sends (and the emulator interprets): a parser to a statement list.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace snapid::protocol {

/// A syntax or subset error; what() reads "line N: ..." and line() gives N (1-based).
class UrScriptSyntaxError : public std::runtime_error {
public:
    UrScriptSyntaxError(int line, const std::string& message);
    int line() const { return _line; }

private:
    int _line;
};

struct UrScriptExpression {
    enum class Kind { Number, Boolean, Variable, Call, List, Pose, Unary, Binary };
    Kind kind = Kind::Number;
    double number = 0.0;
    bool boolean = false;
    /// Variable or function name, or the operator ("-", "not", "+", "==", "and", ...).
    std::string name;
    /// Call arguments, list/pose elements, or the operands of an operator.
    std::vector<UrScriptExpression> operands;
    /// For calls: the keyword of each argument ("" when positional), parallel to operands.
    std::vector<std::string> argumentNames;
    int line = 0;
};

struct UrScriptStatement;

struct UrScriptBranch {
    UrScriptExpression condition;
    std::vector<UrScriptStatement> body;
};

struct UrScriptStatement {
    enum class Kind { Assignment, Call, While, If };
    Kind kind = Kind::Call;
    int line = 0;
    std::string target;             ///< Assignment: the variable
    UrScriptExpression expression;  ///< Assignment value, Call, or While condition
    std::vector<UrScriptStatement> body;   ///< While body
    std::vector<UrScriptBranch> branches;  ///< If: the if and elif branches
    std::vector<UrScriptStatement> elseBody;
};

struct UrScriptParsedProgram {
    std::string name;
    std::vector<UrScriptStatement> body;
};

/// The deepest nesting the parser accepts: each block, parenthesis, list, unary operator and
/// binary operator of a chain adds a level. The interpreter walks the tree recursively, so the
/// limit bounds its stack too; SnapID's programs use fewer than 10.
constexpr int kUrScriptMaxNesting = 100;
/// The longest program text the emulator buffers (SnapID's programs are under 4 KiB).
constexpr std::size_t kUrScriptMaxProgramBytes = std::size_t(1) << 20;

/// Parses one `def name():` ... `end` program of the subset: assignments, calls of movel, movej,
/// speedl, stopl, sleep and the RTDE register functions (read_input_{integer,float,boolean}_register,
/// write_output_{integer,float,boolean}_register), while/if/elif/else blocks closed by `end`,
/// expressions with numbers, True/False, variables, lists, p[...] poses, unary -, not, * /, + -,
/// comparisons, and/or; `#` comments, nested at most kUrScriptMaxNesting levels. Indentation is not significant (blocks end with `end`), but
/// `def` and the final `end` must start in column 1 (docs/protocols.md §2.2). Throws
/// UrScriptSyntaxError naming the line.
UrScriptParsedProgram parseUrScriptSubset(std::string_view text);

/// True if `name` is a function of the subset.
bool isUrScriptSubsetFunction(std::string_view name);

} // namespace snapid::protocol
