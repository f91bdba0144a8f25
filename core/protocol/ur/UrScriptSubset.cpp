// SPDX-License-Identifier: Apache-2.0
// A recursive-descent parser for the URScript subset of docs/protocols.md §2.2/§4 and issue 4.
// Grammar:
//   program   := 'def' NAME '(' ')' ':' NL block 'end'
//   block     := { statement NL }
//   statement := NAME '=' expr | call | 'while' expr ':' block 'end'
//              | 'if' expr ':' block { 'elif' expr ':' block } [ 'else' ':' block ] 'end'
//   expr      := or ; or := and {'or' and} ; and := not {'and' not} ; not := 'not' not | cmp
//   cmp       := sum [('=='|'!='|'<'|'<='|'>'|'>=') sum] ; sum := term {('+'|'-') term}
//   term      := unary {('*'|'/') unary} ; unary := '-' unary | primary
//   primary   := NUMBER | True | False | NAME | call | '[' list ']' | 'p' '[' list ']' | '(' expr ')'
#include "protocol/ur/UrScriptSubset.h"

#include <array>
#include <cctype>
#include <charconv>

namespace snapid::protocol {
namespace {

struct FunctionSignature {
    std::string_view name;
    std::size_t minArguments;
    std::size_t maxArguments;
};

constexpr std::array<FunctionSignature, 11> kFunctions{{
    {"movel", 1, 5}, {"movej", 1, 5}, {"speedl", 2, 4}, {"stopl", 1, 2}, {"sleep", 1, 1},
    {"read_input_integer_register", 1, 1}, {"read_input_float_register", 1, 1},
    {"read_input_boolean_register", 1, 1}, {"write_output_integer_register", 2, 2},
    {"write_output_float_register", 2, 2}, {"write_output_boolean_register", 2, 2},
}};

const FunctionSignature* signatureOf(std::string_view name) {
    for (const FunctionSignature& f : kFunctions)
        if (f.name == name) return &f;
    return nullptr;
}

enum class TokenKind { Name, Number, Symbol, Newline, End };

struct Token {
    TokenKind kind;
    std::string text;
    double number = 0.0;
    int line = 0;
    int column = 0;  // 1-based
};

std::vector<Token> tokenize(std::string_view text) {
    std::vector<Token> tokens;
    int line = 1;
    std::size_t lineStart = 0;
    std::size_t i = 0;
    auto column = [&] { return static_cast<int>(i - lineStart) + 1; };
    while (i < text.size()) {
        const char c = text[i];
        if (c == '\n') {
            if (tokens.empty() || tokens.back().kind != TokenKind::Newline)
                tokens.push_back({TokenKind::Newline, "\\n", 0.0, line, column()});
            ++i;
            ++line;
            lineStart = i;
        } else if (c == ' ' || c == '\t' || c == '\r') {
            ++i;
        } else if (c == '#') {
            while (i < text.size() && text[i] != '\n') ++i;
        } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            const std::size_t start = i;
            const int col = column();
            while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) ++i;
            tokens.push_back({TokenKind::Name, std::string(text.substr(start, i - start)), 0.0, line, col});
        } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
            const int col = column();
            double value = 0.0;
            const auto [end, ec] = std::from_chars(text.data() + i, text.data() + text.size(), value);
            if (ec != std::errc())
                throw UrScriptSyntaxError(line, "invalid number at column " + std::to_string(col));
            const std::size_t length = static_cast<std::size_t>(end - (text.data() + i));
            tokens.push_back({TokenKind::Number, std::string(text.substr(i, length)), value, line, col});
            i += length;
        } else {
            static constexpr std::array<std::string_view, 4> twoChar{"==", "!=", "<=", ">="};
            std::string symbol(1, c);
            if (i + 1 < text.size())
                for (std::string_view t : twoChar)
                    if (text.substr(i, 2) == t) symbol = std::string(t);
            if (symbol.size() == 1 && std::string_view("()[],:=+-*/<>").find(c) == std::string_view::npos)
                throw UrScriptSyntaxError(line, "unexpected character '" + symbol + "' at column " +
                                                    std::to_string(column()));
            tokens.push_back({TokenKind::Symbol, symbol, 0.0, line, column()});
            i += symbol.size();
        }
    }
    if (tokens.empty() || tokens.back().kind != TokenKind::Newline)
        tokens.push_back({TokenKind::Newline, "\\n", 0.0, line, column()});
    tokens.push_back({TokenKind::End, "end of text", 0.0, line, column()});
    return tokens;
}

bool isKeyword(std::string_view s) {
    return s == "def" || s == "end" || s == "while" || s == "if" || s == "elif" || s == "else" ||
           s == "and" || s == "or" || s == "not" || s == "True" || s == "False";
}

class Parser {
public:
    explicit Parser(std::vector<Token> tokens) : _tokens(std::move(tokens)) {}

    UrScriptParsedProgram program() {
        skipNewlines();
        const Token& def = peek();
        if (!isName("def")) fail(def, "expected 'def <name>():' to start the program");
        if (def.column != 1) fail(def, "'def' must start in column 1");
        advance();
        UrScriptParsedProgram p;
        p.name = expectName("program name").text;
        expectSymbol("(");
        expectSymbol(")");
        expectSymbol(":");
        expectNewline();
        p.body = block({"end"}, def.line, "def " + p.name);
        const Token& end = peek();
        if (!isName("end")) fail(end, "expected 'end' to close 'def " + p.name + "'");
        if (end.column != 1) fail(end, "the program's closing 'end' must start in column 1");
        advance();
        skipNewlines();
        if (peek().kind != TokenKind::End) fail(peek(), "unexpected '" + peek().text + "' after the program's 'end'");
        return p;
    }

private:
    std::vector<Token> _tokens;
    std::size_t _position = 0;
    int _depth = 0;

    // The levels a parse function adds, given back when it returns (so a chain's operators count
    // until the chain ends: a left-deep tree is as deep as its chain).
    class Nesting {
    public:
        explicit Nesting(Parser& parser) : _parser(parser), _saved(parser._depth) {}
        ~Nesting() { _parser._depth = _saved; }
        Nesting(const Nesting&) = delete;
        Nesting& operator=(const Nesting&) = delete;
        void enter(const Token& at) {
            if (++_parser._depth > kUrScriptMaxNesting)
                fail(at, "nested deeper than " + std::to_string(kUrScriptMaxNesting) +
                             " levels (blocks, parentheses, lists and operators)");
        }

    private:
        Parser& _parser;
        int _saved;
    };

    const Token& peek(std::size_t ahead = 0) const {
        return _tokens[std::min(_position + ahead, _tokens.size() - 1)];
    }
    const Token& advance() { return _tokens[std::min(_position++, _tokens.size() - 1)]; }
    bool isName(std::string_view text, std::size_t ahead = 0) const {
        return peek(ahead).kind == TokenKind::Name && peek(ahead).text == text;
    }
    bool isSymbol(std::string_view text) const {
        return peek().kind == TokenKind::Symbol && peek().text == text;
    }
    [[noreturn]] static void fail(const Token& at, const std::string& message) {
        throw UrScriptSyntaxError(at.line, message);
    }
    void skipNewlines() {
        while (peek().kind == TokenKind::Newline) advance();
    }
    const Token& expectName(const std::string& what) {
        if (peek().kind != TokenKind::Name || isKeyword(peek().text))
            fail(peek(), "expected " + what + ", got '" + peek().text + "'");
        return advance();
    }
    void expectSymbol(std::string_view s) {
        if (!isSymbol(s)) fail(peek(), "expected '" + std::string(s) + "', got '" + peek().text + "'");
        advance();
    }
    void expectNewline() {
        if (peek().kind != TokenKind::Newline)
            fail(peek(), "expected the end of the line, got '" + peek().text + "'");
        skipNewlines();
    }

    // Statements until one of `terminators` (not consumed).
    // A missing 'end' is reported on the line of the block's opener, where the reader must look.
    std::vector<UrScriptStatement> block(std::initializer_list<std::string_view> terminators,
                                         int openerLine, const std::string& opener) {
        Nesting nesting(*this);
        nesting.enter(peek());
        std::vector<UrScriptStatement> statements;
        for (;;) {
            skipNewlines();
            if (peek().kind == TokenKind::End)
                throw UrScriptSyntaxError(openerLine, "missing 'end' for '" + opener + "' (reached the end of the text)");
            for (std::string_view t : terminators)
                if (isName(t)) return statements;
            statements.push_back(statement());
        }
    }

    UrScriptStatement statement() {
        const Token& first = peek();
        UrScriptStatement s;
        s.line = first.line;
        if (isName("while")) {
            advance();
            s.kind = UrScriptStatement::Kind::While;
            s.expression = expression();
            expectSymbol(":");
            expectNewline();
            s.body = block({"end"}, s.line, "while");
            advance();
        } else if (isName("if")) {
            advance();
            s.kind = UrScriptStatement::Kind::If;
            for (;;) {
                UrScriptBranch branch;
                branch.condition = expression();
                expectSymbol(":");
                expectNewline();
                branch.body = block({"elif", "else", "end"}, s.line, "if");
                s.branches.push_back(std::move(branch));
                if (isName("elif")) {
                    advance();
                    continue;
                }
                break;
            }
            if (isName("else")) {
                advance();
                expectSymbol(":");
                expectNewline();
                s.elseBody = block({"end"}, s.line, "if");
            }
            advance();  // 'end'
        } else if (first.kind == TokenKind::Name && !isKeyword(first.text) && peek(1).kind == TokenKind::Symbol &&
                   peek(1).text == "=") {
            s.kind = UrScriptStatement::Kind::Assignment;
            s.target = advance().text;
            advance();
            s.expression = expression();
        } else if (first.kind == TokenKind::Name && !isKeyword(first.text) && peek(1).kind == TokenKind::Symbol &&
                   peek(1).text == "(") {
            s.kind = UrScriptStatement::Kind::Call;
            s.expression = call();
        } else {
            fail(first, "expected a statement (assignment, call, while or if), got '" + first.text + "'");
        }
        expectNewline();
        return s;
    }

    UrScriptExpression call() {
        const Token& nameToken = advance();
        const FunctionSignature* signature = signatureOf(nameToken.text);
        if (!signature) fail(nameToken, "function '" + nameToken.text + "' is not in the SnapID URScript subset");
        UrScriptExpression e;
        e.kind = UrScriptExpression::Kind::Call;
        e.name = nameToken.text;
        e.line = nameToken.line;
        expectSymbol("(");
        if (!isSymbol(")")) {
            for (;;) {
                std::string keyword;
                if (peek().kind == TokenKind::Name && peek(1).kind == TokenKind::Symbol && peek(1).text == "=") {
                    keyword = advance().text;
                    advance();
                } else if (!e.argumentNames.empty() && !e.argumentNames.back().empty()) {
                    fail(peek(), "positional argument after a keyword argument in '" + e.name + "'");
                }
                e.operands.push_back(expression());
                e.argumentNames.push_back(keyword);
                if (!isSymbol(",")) break;
                advance();
            }
        }
        expectSymbol(")");
        if (e.operands.size() < signature->minArguments || e.operands.size() > signature->maxArguments)
            fail(nameToken, "'" + e.name + "' takes " + std::to_string(signature->minArguments) +
                                (signature->minArguments == signature->maxArguments
                                     ? ""
                                     : " to " + std::to_string(signature->maxArguments)) +
                                " arguments, got " + std::to_string(e.operands.size()));
        return e;
    }

    static UrScriptExpression binary(std::string op, UrScriptExpression a, UrScriptExpression b, int line) {
        UrScriptExpression e;
        e.kind = UrScriptExpression::Kind::Binary;
        e.name = std::move(op);
        e.line = line;
        e.operands.push_back(std::move(a));
        e.operands.push_back(std::move(b));
        return e;
    }

    UrScriptExpression expression() {
        Nesting nesting(*this);
        nesting.enter(peek());
        return orExpression();
    }

    UrScriptExpression orExpression() {
        Nesting nesting(*this);
        UrScriptExpression e = andExpression();
        while (isName("or")) {
            nesting.enter(peek());
            const int line = advance().line;
            e = binary("or", std::move(e), andExpression(), line);
        }
        return e;
    }
    UrScriptExpression andExpression() {
        Nesting nesting(*this);
        UrScriptExpression e = notExpression();
        while (isName("and")) {
            nesting.enter(peek());
            const int line = advance().line;
            e = binary("and", std::move(e), notExpression(), line);
        }
        return e;
    }
    UrScriptExpression notExpression() {
        if (isName("not")) {
            Nesting nesting(*this);
            nesting.enter(peek());
            UrScriptExpression e;
            e.kind = UrScriptExpression::Kind::Unary;
            e.name = "not";
            e.line = advance().line;
            e.operands.push_back(notExpression());
            return e;
        }
        return comparison();
    }
    UrScriptExpression comparison() {
        UrScriptExpression e = sum();
        for (std::string_view op : {"==", "!=", "<", "<=", ">", ">="})
            if (isSymbol(op)) {
                const int line = advance().line;
                return binary(std::string(op), std::move(e), sum(), line);
            }
        return e;
    }
    UrScriptExpression sum() {
        Nesting nesting(*this);
        UrScriptExpression e = term();
        while (isSymbol("+") || isSymbol("-")) {
            nesting.enter(peek());
            const Token& op = advance();
            e = binary(op.text, std::move(e), term(), op.line);
        }
        return e;
    }
    UrScriptExpression term() {
        Nesting nesting(*this);
        UrScriptExpression e = unary();
        while (isSymbol("*") || isSymbol("/")) {
            nesting.enter(peek());
            const Token& op = advance();
            e = binary(op.text, std::move(e), unary(), op.line);
        }
        return e;
    }
    UrScriptExpression unary() {
        if (isSymbol("-")) {
            Nesting nesting(*this);
            nesting.enter(peek());
            UrScriptExpression e;
            e.kind = UrScriptExpression::Kind::Unary;
            e.name = "-";
            e.line = advance().line;
            e.operands.push_back(unary());
            return e;
        }
        return primary();
    }
    UrScriptExpression list(UrScriptExpression::Kind kind, int line) {
        UrScriptExpression e;
        e.kind = kind;
        e.line = line;
        expectSymbol("[");
        if (!isSymbol("]")) {
            for (;;) {
                e.operands.push_back(expression());
                if (!isSymbol(",")) break;
                advance();
            }
        }
        expectSymbol("]");
        if (kind == UrScriptExpression::Kind::Pose && e.operands.size() != 6)
            fail(peek(), "a pose p[...] needs 6 elements, got " + std::to_string(e.operands.size()));
        return e;
    }
    UrScriptExpression primary() {
        const Token& t = peek();
        UrScriptExpression e;
        e.line = t.line;
        if (t.kind == TokenKind::Number) {
            e.kind = UrScriptExpression::Kind::Number;
            e.number = advance().number;
            return e;
        }
        if (isSymbol("(")) {
            advance();
            e = expression();
            expectSymbol(")");
            return e;
        }
        if (isSymbol("[")) return list(UrScriptExpression::Kind::List, t.line);
        if (t.kind == TokenKind::Name) {
            if (t.text == "True" || t.text == "False") {
                e.kind = UrScriptExpression::Kind::Boolean;
                e.boolean = advance().text == "True";
                return e;
            }
            if (t.text == "p" && peek(1).kind == TokenKind::Symbol && peek(1).text == "[") {
                advance();
                return list(UrScriptExpression::Kind::Pose, t.line);
            }
            if (isKeyword(t.text)) fail(t, "unexpected '" + t.text + "' in an expression");
            if (peek(1).kind == TokenKind::Symbol && peek(1).text == "(") return call();
            e.kind = UrScriptExpression::Kind::Variable;
            e.name = advance().text;
            return e;
        }
        fail(t, "expected an expression, got '" + t.text + "'");
    }
};

} // namespace

UrScriptSyntaxError::UrScriptSyntaxError(int line, const std::string& message)
    : std::runtime_error("line " + std::to_string(line) + ": " + message), _line(line) {}

bool isUrScriptSubsetFunction(std::string_view name) { return signatureOf(name) != nullptr; }

UrScriptParsedProgram parseUrScriptSubset(std::string_view text) {
    if (text.size() > kUrScriptMaxProgramBytes)
        throw UrScriptSyntaxError(1, "the program has " + std::to_string(text.size()) + " bytes, more than " +
                                         std::to_string(kUrScriptMaxProgramBytes) + " allowed");
    return Parser(tokenize(text)).program();
}

} // namespace snapid::protocol
