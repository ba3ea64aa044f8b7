//! Tokenizer and Pratt parser of BT.CPP's scripting language, producing a flat AST (`Program`).
//!
//! Grammar and binding powers follow BT.CPP 4.10 (`src/script_parser.cpp`), loosest first:
//! assignment `:= = += -= *= /=` (right side is a full expression; non-associative),
//! ternary `c ? a : b` (right-associative in its else branch), `||`, `&&`, comparisons
//! `== != < <= > >=` (chainable: `1 < x < 3` means `1 < x && x < 3`), `|` `^`, `&`,
//! `+ - ..`, `* /`, prefix `- ! ~`. Statements are separated by optional `;`
//! (as in BT.CPP, `a:=1 b:=2` is two statements). Strings are single-quoted, without escapes.
//! Numbers: decimal integers, hex `0x1F`, reals `3.5`, `1e-3`. `true`/`false`. Identifiers are
//! `[A-Za-z_@][A-Za-z0-9_]*` (so `@key` names a root-blackboard entry).
//!
//! Deliberate differences from BT.CPP, all found at load time instead of at run time or silently:
//! an assignment to something that is not a key is a syntax error; an integer literal that does
//! not fit in `i64` is an error (BT.CPP silently reads 0); nesting deeper than [`MAX_DEPTH`] is an
//! error (so evaluation can never overflow the stack).

use super::value::{Location, ScriptError};

/// Maximum depth of the expression tree (and of parser recursion).
pub const MAX_DEPTH: usize = 256;

pub(crate) type NodeId = u32;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum UnOp {
    Neg,
    Not,
    Complement,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Concat,
    BitAnd,
    BitOr,
    BitXor,
    And,
    Or,
}

impl BinOp {
    pub(crate) fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Concat => "..",
            BinOp::BitAnd => "&",
            BinOp::BitOr => "|",
            BinOp::BitXor => "^",
            BinOp::And => "&&",
            BinOp::Or => "||",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum CmpOp {
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
}

impl CmpOp {
    pub(crate) fn symbol(self) -> &'static str {
        match self {
            CmpOp::Eq => "==",
            CmpOp::Ne => "!=",
            CmpOp::Lt => "<",
            CmpOp::Le => "<=",
            CmpOp::Gt => ">",
            CmpOp::Ge => ">=",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum AssignOp {
    Create,
    Existing,
    Add,
    Sub,
    Mul,
    Div,
}

impl AssignOp {
    pub(crate) fn symbol(self) -> &'static str {
        match self {
            AssignOp::Create => ":=",
            AssignOp::Existing => "=",
            AssignOp::Add => "+=",
            AssignOp::Sub => "-=",
            AssignOp::Mul => "*=",
            AssignOp::Div => "/=",
        }
    }
}

/// A piece of the program's source (`start..end` byte offsets): names and string literals
/// point into [`Program::src`] instead of owning a copy, so parsing allocates per program, not
/// per token.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Span {
    pub start: u32,
    pub end: u32,
}

#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Node {
    Bool(bool),
    Int(i64),
    Double(f64),
    Str(Span),
    Name(Span),
    Unary {
        op: UnOp,
        rhs: NodeId,
    },
    Binary {
        op: BinOp,
        lhs: NodeId,
        rhs: NodeId,
    },
    /// `first op0 x0 op1 x1 ...`; each entry carries the byte offset of its operator.
    Compare {
        first: NodeId,
        rest: Box<[(CmpOp, NodeId, u32)]>,
    },
    Ternary {
        cond: NodeId,
        then: NodeId,
        otherwise: NodeId,
    },
    Assign {
        op: AssignOp,
        key: Span,
        rhs: NodeId,
        op_offset: u32,
    },
}

/// A node and the byte offset in the script of the token that produced it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Spanned {
    pub node: Node,
    pub offset: u32,
}

/// A parsed script: a flat arena of nodes plus the statements to run in order.
/// Parsing allocates; evaluating a numeric program does not.
#[derive(Debug, Clone)]
pub struct Program {
    pub(crate) src: Box<str>,
    pub(crate) nodes: Vec<Spanned>,
    pub(crate) statements: Vec<NodeId>,
    /// For every node: the index of its key among the program's distinct keys (`Name`,
    /// `Assign`), else `u16::MAX`.
    pub(crate) key_slot: Vec<u16>,
    /// Handles of the keys in the environment that last evaluated the program.
    pub(crate) cache: KeyCache,
    /// How each statement runs (empty when none is compiled): see `fast.rs`.
    pub(crate) plan: Vec<super::fast::FastStatement>,
    /// The compiled numeric statements' ops.
    pub(crate) ops: Vec<super::fast::Op>,
}

impl PartialEq for Program {
    fn eq(&self, other: &Self) -> bool {
        self.src == other.src && self.nodes == other.nodes && self.statements == other.statements
    }
}

/// What a key of a program resolved to in an environment (see
/// [`super::ScriptEnv::resolution_owner`]): unresolved, an enum name, or an entry handle.
pub(crate) const UNRESOLVED: u32 = u32::MAX;
/// The key is a registered enum name (enums shadow keys).
pub(crate) const ENUM_NAME: u32 = u32::MAX - 1;

/// Per-program cache of key handles, valid for one environment identity (`owner`).
#[derive(Debug, Clone, Default)]
pub(crate) struct KeyCache {
    pub(crate) owner: std::cell::Cell<u64>,
    pub(crate) handles: Box<[std::cell::Cell<u32>]>,
}

impl KeyCache {
    /// The cache for `env`, reset when it was filled by another environment; `None` when the
    /// environment has no stable handles.
    #[inline]
    pub(crate) fn for_env<E: super::ScriptEnv + ?Sized>(&self, env: &E) -> Option<&[std::cell::Cell<u32>]> {
        let owner = env.resolution_owner()?;
        if self.owner.get() != owner {
            for h in self.handles.iter() {
                h.set(UNRESOLVED);
            }
            self.owner.set(owner);
        }
        Some(&self.handles)
    }
}

/// Numbers the distinct keys of `nodes` (names read and keys assigned).
fn key_slots(src: &str, nodes: &[Spanned]) -> (Vec<u16>, usize) {
    let mut keys: Vec<&str> = Vec::new();
    let slots = nodes
        .iter()
        .map(|n| {
            let key = match &n.node {
                Node::Name(k) | Node::Assign { key: k, .. } => k.text(src),
                _ => return u16::MAX,
            };
            let i = keys.iter().position(|k| *k == key).unwrap_or_else(|| {
                keys.push(key);
                keys.len() - 1
            });
            u16::try_from(i).unwrap_or(u16::MAX)
        })
        .collect();
    (slots, keys.len())
}

impl Span {
    /// The text of the span in `src`.
    pub(crate) fn text(self, src: &str) -> &str {
        src.get(self.start as usize..self.end as usize).unwrap_or("")
    }
}

impl Program {
    /// The text of `span` in this program's source.
    pub(crate) fn text(&self, span: Span) -> &str {
        span.text(&self.src)
    }

    /// The script text this program was parsed from.
    pub fn source(&self) -> &str {
        &self.src
    }

    /// Keys this script assigns (`x := ..`, `x += ..`), in order of appearance, possibly repeated.
    pub fn written_keys(&self) -> impl Iterator<Item = &str> + '_ {
        self.nodes.iter().filter_map(|n| match &n.node {
            Node::Assign { key, .. } => Some(self.text(*key)),
            _ => None,
        })
    }

    /// Names this script reads (keys or enum names), in order of appearance, possibly repeated.
    pub fn read_names(&self) -> impl Iterator<Item = &str> + '_ {
        self.nodes.iter().filter_map(|n| match &n.node {
            Node::Name(name) => Some(self.text(*name)),
            Node::Assign { op, key, .. } if !matches!(op, AssignOp::Create | AssignOp::Existing) => {
                Some(self.text(*key))
            }
            _ => None,
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Tokenizer

#[derive(Debug, Clone, Copy, PartialEq)]
enum Tok {
    Int(i64),
    Real(f64),
    Str,
    Ident,
    True,
    False,
    Plus,
    Minus,
    Star,
    Slash,
    DotDot,
    Amp,
    Pipe,
    Caret,
    Tilde,
    Bang,
    AmpAmp,
    PipePipe,
    EqEq,
    BangEq,
    Lt,
    Le,
    Gt,
    Ge,
    ColonEq,
    Eq,
    PlusEq,
    MinusEq,
    StarEq,
    SlashEq,
    Question,
    Colon,
    LParen,
    RParen,
    Semi,
    Eof,
}

#[derive(Debug, Clone, Copy)]
struct Token {
    tok: Tok,
    start: usize,
    end: usize,
}

fn is_ident_start(b: u8) -> bool {
    b.is_ascii_alphabetic() || b == b'_' || b == b'@'
}

fn is_ident_char(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

/// The span `start..end` (the source is shorter than 4 GiB, checked by [`parse`]).
fn span(start: usize, end: usize) -> Span {
    Span {
        start: start as u32,
        end: end as u32,
    }
}

fn syntax(src: &str, offset: usize, message: String) -> ScriptError {
    ScriptError::Syntax {
        at: Location::in_source(src, offset),
        message,
    }
}

fn tokenize(src: &str) -> Result<Vec<Token>, ScriptError> {
    // A token every three bytes or so in typical scripts (`a := a + 1`): few regrowths.
    let mut tokens = Vec::with_capacity(src.len() / 3 + 2);
    tokenize_into(src, &mut tokens)?;
    Ok(tokens)
}

/// Appends the tokens of `src` (then `Eof`) to `tokens`.
fn tokenize_into(src: &str, tokens: &mut Vec<Token>) -> Result<(), ScriptError> {
    let bytes = src.as_bytes();
    let len = bytes.len();
    let mut i = 0;
    while i < len {
        let c = bytes[i];
        if matches!(c, b' ' | b'\t' | b'\n' | b'\r') {
            i += 1;
            continue;
        }
        let start = i;
        if c == b'\'' {
            match bytes[i + 1..].iter().position(|&b| b == b'\'') {
                Some(n) => {
                    i += n + 2;
                    tokens.push(Token {
                        tok: Tok::Str,
                        start,
                        end: i,
                    });
                    continue;
                }
                None => {
                    return Err(syntax(
                        src,
                        start,
                        "unterminated string literal (missing closing ')".to_owned(),
                    ));
                }
            }
        }
        if c.is_ascii_digit() {
            let tok = scan_number(src, &mut i)?;
            tokens.push(Token { tok, start, end: i });
            continue;
        }
        if is_ident_start(c) {
            i += 1;
            while i < len && is_ident_char(bytes[i]) {
                i += 1;
            }
            let tok = match &src[start..i] {
                "true" => Tok::True,
                "false" => Tok::False,
                _ => Tok::Ident,
            };
            tokens.push(Token { tok, start, end: i });
            continue;
        }
        let next = bytes.get(i + 1).copied().unwrap_or(0);
        let two = match (c, next) {
            (b'.', b'.') => Some(Tok::DotDot),
            (b'&', b'&') => Some(Tok::AmpAmp),
            (b'|', b'|') => Some(Tok::PipePipe),
            (b'=', b'=') => Some(Tok::EqEq),
            (b'!', b'=') => Some(Tok::BangEq),
            (b'<', b'=') => Some(Tok::Le),
            (b'>', b'=') => Some(Tok::Ge),
            (b':', b'=') => Some(Tok::ColonEq),
            (b'+', b'=') => Some(Tok::PlusEq),
            (b'-', b'=') => Some(Tok::MinusEq),
            (b'*', b'=') => Some(Tok::StarEq),
            (b'/', b'=') => Some(Tok::SlashEq),
            _ => None,
        };
        if let Some(tok) = two {
            i += 2;
            tokens.push(Token { tok, start, end: i });
            continue;
        }
        let one = match c {
            b'+' => Tok::Plus,
            b'-' => Tok::Minus,
            b'*' => Tok::Star,
            b'/' => Tok::Slash,
            b'&' => Tok::Amp,
            b'|' => Tok::Pipe,
            b'^' => Tok::Caret,
            b'~' => Tok::Tilde,
            b'!' => Tok::Bang,
            b'<' => Tok::Lt,
            b'>' => Tok::Gt,
            b'=' => Tok::Eq,
            b'?' => Tok::Question,
            b':' => Tok::Colon,
            b'(' => Tok::LParen,
            b')' => Tok::RParen,
            b';' => Tok::Semi,
            _ => {
                let ch = src[start..].chars().next().unwrap_or('?');
                let hint = if ch == '"' {
                    " (strings use single quotes: 'text')"
                } else {
                    ""
                };
                return Err(syntax(src, start, format!("unexpected character {ch:?}{hint}")));
            }
        };
        i += 1;
        tokens.push(Token {
            tok: one,
            start,
            end: i,
        });
    }
    tokens.push(Token {
        tok: Tok::Eof,
        start: len,
        end: len,
    });
    Ok(())
}

/// Scan a number starting at `*i` (a digit), with BT.CPP's rules: `65..` is `65` then `..`;
/// `65.`, `3e`, `3foo`, `0x`, `0x1.5` are malformed.
fn scan_number(src: &str, i: &mut usize) -> Result<Tok, ScriptError> {
    let bytes = src.as_bytes();
    let len = bytes.len();
    let start = *i;
    let malformed = |end: &mut usize| {
        while *end < len && (is_ident_char(bytes[*end]) || bytes[*end] == b'.') {
            *end += 1;
        }
        syntax(src, start, format!("malformed number '{}'", &src[start..*end]))
    };
    if bytes[start] == b'0' && matches!(bytes.get(start + 1), Some(b'x' | b'X')) {
        *i += 2;
        let digits = *i;
        while *i < len && bytes[*i].is_ascii_hexdigit() {
            *i += 1;
        }
        if *i == digits || (*i < len && (bytes[*i] == b'.' || is_ident_char(bytes[*i]))) {
            return Err(malformed(i));
        }
        return i64::from_str_radix(&src[digits..*i], 16).map(Tok::Int).map_err(|_| {
            syntax(
                src,
                start,
                format!("integer literal '{}' does not fit in 64 bits", &src[start..*i]),
            )
        });
    }
    let mut is_real = false;
    while *i < len && bytes[*i].is_ascii_digit() {
        *i += 1;
    }
    if *i < len && bytes[*i] == b'.' {
        match bytes.get(*i + 1) {
            Some(b'.') => {}
            Some(b) if b.is_ascii_digit() => {
                is_real = true;
                *i += 1;
                while *i < len && bytes[*i].is_ascii_digit() {
                    *i += 1;
                }
            }
            _ => {
                *i += 1;
                return Err(malformed(i));
            }
        }
    }
    if *i < len && matches!(bytes[*i], b'e' | b'E') {
        is_real = true;
        *i += 1;
        if *i < len && matches!(bytes[*i], b'+' | b'-') {
            *i += 1;
        }
        if *i >= len || !bytes[*i].is_ascii_digit() {
            return Err(malformed(i));
        }
        while *i < len && bytes[*i].is_ascii_digit() {
            *i += 1;
        }
    }
    if *i < len && is_ident_start(bytes[*i]) {
        return Err(malformed(i));
    }
    let text = &src[start..*i];
    if is_real {
        text.parse::<f64>()
            .map(Tok::Real)
            .map_err(|_| syntax(src, start, format!("malformed number '{text}'")))
    } else {
        text.parse::<i64>()
            .map(Tok::Int)
            .map_err(|_| syntax(src, start, format!("integer literal '{text}' does not fit in 64 bits")))
    }
}

// ---------------------------------------------------------------------------------------------
// Parser

const BP_ASSIGN: i32 = 2;
const BP_TERNARY: i32 = 4;
const BP_COMPARISON: i32 = 10;
const BP_PREFIX: i32 = 20;

fn left_bp(tok: Tok) -> i32 {
    match tok {
        Tok::ColonEq | Tok::Eq | Tok::PlusEq | Tok::MinusEq | Tok::StarEq | Tok::SlashEq => BP_ASSIGN,
        Tok::Question => BP_TERNARY,
        Tok::PipePipe => 6,
        Tok::AmpAmp => 8,
        Tok::EqEq | Tok::BangEq | Tok::Lt | Tok::Le | Tok::Gt | Tok::Ge => BP_COMPARISON,
        Tok::Pipe | Tok::Caret => 12,
        Tok::Amp => 14,
        Tok::Plus | Tok::Minus | Tok::DotDot => 16,
        Tok::Star | Tok::Slash => 18,
        _ => -1,
    }
}

fn comparison(tok: Tok) -> Option<CmpOp> {
    Some(match tok {
        Tok::EqEq => CmpOp::Eq,
        Tok::BangEq => CmpOp::Ne,
        Tok::Lt => CmpOp::Lt,
        Tok::Le => CmpOp::Le,
        Tok::Gt => CmpOp::Gt,
        Tok::Ge => CmpOp::Ge,
        _ => return None,
    })
}

fn assignment(tok: Tok) -> Option<AssignOp> {
    Some(match tok {
        Tok::ColonEq => AssignOp::Create,
        Tok::Eq => AssignOp::Existing,
        Tok::PlusEq => AssignOp::Add,
        Tok::MinusEq => AssignOp::Sub,
        Tok::StarEq => AssignOp::Mul,
        Tok::SlashEq => AssignOp::Div,
        _ => return None,
    })
}

fn binary(tok: Tok) -> Option<BinOp> {
    Some(match tok {
        Tok::Plus => BinOp::Add,
        Tok::Minus => BinOp::Sub,
        Tok::Star => BinOp::Mul,
        Tok::Slash => BinOp::Div,
        Tok::DotDot => BinOp::Concat,
        Tok::Amp => BinOp::BitAnd,
        Tok::Pipe => BinOp::BitOr,
        Tok::Caret => BinOp::BitXor,
        Tok::AmpAmp => BinOp::And,
        Tok::PipePipe => BinOp::Or,
        _ => return None,
    })
}

struct Parser<'s> {
    src: &'s str,
    tokens: Vec<Token>,
    pos: usize,
    nodes: Vec<Spanned>,
    depths: Vec<u16>,
    recursion: usize,
}

impl<'s> Parser<'s> {
    fn peek(&self) -> Token {
        self.tokens[self.pos]
    }

    fn advance(&mut self) -> Token {
        let t = self.tokens[self.pos];
        if t.tok != Tok::Eof {
            self.pos += 1;
        }
        t
    }

    fn describe(&self, t: Token) -> String {
        match t.tok {
            Tok::Eof => "end of script".to_owned(),
            Tok::Str => format!("string {}", &self.src[t.start..t.end]),
            _ => format!("'{}'", &self.src[t.start..t.end]),
        }
    }

    fn error(&self, offset: usize, message: String) -> ScriptError {
        syntax(self.src, offset, message)
    }

    fn push(&mut self, node: Node, offset: usize, children: &[NodeId]) -> Result<NodeId, ScriptError> {
        let depth = 1 + children.iter().map(|&c| self.depths[c as usize]).max().unwrap_or(0);
        if usize::from(depth) > MAX_DEPTH {
            return Err(self.error(
                offset,
                format!("expression nested too deeply (more than {MAX_DEPTH} levels)"),
            ));
        }
        let id = NodeId::try_from(self.nodes.len()).map_err(|_| self.error(offset, "script too long".to_owned()))?;
        let offset = u32::try_from(offset).map_err(|_| self.error(0, "script too long".to_owned()))?;
        self.nodes.push(Spanned { node, offset });
        self.depths.push(depth);
        Ok(id)
    }

    /// Parses every statement, appending their root nodes to `statements`.
    fn parse_statements(&mut self, statements: &mut Vec<NodeId>) -> Result<(), ScriptError> {
        if self.peek().tok == Tok::Eof {
            return Err(self.error(0, "empty script".to_owned()));
        }
        while self.peek().tok != Tok::Eof {
            statements.push(self.parse_expr(0)?);
            while self.peek().tok == Tok::Semi {
                self.advance();
            }
        }
        Ok(())
    }

    fn parse_all(mut self) -> Result<Program, ScriptError> {
        let mut statements = Vec::new();
        self.parse_statements(&mut statements)?;
        let (key_slot, keys) = key_slots(self.src, &self.nodes);
        let (plan, ops) = super::fast::compile(&self.nodes, &key_slot, &statements);
        Ok(Program {
            plan,
            ops,
            src: self.src.into(),
            nodes: self.nodes,
            statements,
            key_slot,
            cache: KeyCache {
                owner: std::cell::Cell::new(0),
                handles: (0..keys).map(|_| std::cell::Cell::new(UNRESOLVED)).collect(),
            },
        })
    }

    fn parse_expr(&mut self, min_bp: i32) -> Result<NodeId, ScriptError> {
        self.recursion += 1;
        if self.recursion > MAX_DEPTH {
            let at = self.peek().start;
            return Err(self.error(
                at,
                format!("expression nested too deeply (more than {MAX_DEPTH} levels)"),
            ));
        }
        let result = self.parse_expr_inner(min_bp);
        self.recursion -= 1;
        result
    }

    fn parse_expr_inner(&mut self, min_bp: i32) -> Result<NodeId, ScriptError> {
        let mut left = self.parse_prefix()?;
        loop {
            let t = self.peek();
            let lbp = left_bp(t.tok);
            if lbp < 0 || lbp < min_bp {
                return Ok(left);
            }
            if let Some(op) = assignment(t.tok) {
                return self.parse_assignment(left, op);
            }
            if t.tok == Tok::Question {
                return self.parse_ternary(left);
            }
            if comparison(t.tok).is_some() {
                left = self.parse_comparison(left)?;
                continue;
            }
            let Some(op) = binary(t.tok) else {
                return Ok(left);
            };
            self.advance();
            let right = self.parse_expr(lbp + 1)?;
            left = self.push(
                Node::Binary {
                    op,
                    lhs: left,
                    rhs: right,
                },
                t.start,
                &[left, right],
            )?;
        }
    }

    fn parse_prefix(&mut self) -> Result<NodeId, ScriptError> {
        let t = self.peek();
        let unary = match t.tok {
            Tok::Minus => Some(UnOp::Neg),
            Tok::Bang => Some(UnOp::Not),
            Tok::Tilde => Some(UnOp::Complement),
            _ => None,
        };
        if let Some(op) = unary {
            self.advance();
            let rhs = self.parse_expr(BP_PREFIX)?;
            return self.push(Node::Unary { op, rhs }, t.start, &[rhs]);
        }
        let node = match t.tok {
            Tok::LParen => {
                self.advance();
                let inner = self.parse_expr(0)?;
                let close = self.peek();
                if close.tok != Tok::RParen {
                    let open = Location::in_source(self.src, t.start);
                    return Err(self.error(
                        close.start,
                        format!(
                            "expected ')' to close the '(' at {open}, found {}",
                            self.describe(close)
                        ),
                    ));
                }
                self.advance();
                return Ok(inner);
            }
            Tok::True => Node::Bool(true),
            Tok::False => Node::Bool(false),
            Tok::Int(i) => Node::Int(i),
            Tok::Real(d) => Node::Double(d),
            Tok::Str => Node::Str(span(t.start + 1, t.end - 1)),
            Tok::Ident => Node::Name(span(t.start, t.end)),
            _ => {
                let message = match self.pos.checked_sub(1).map(|p| self.tokens[p]) {
                    Some(prev) if prev.tok != Tok::Semi => {
                        format!(
                            "expected an expression after {}, found {}",
                            self.describe(prev),
                            self.describe(t)
                        )
                    }
                    _ => format!("expected an expression, found {}", self.describe(t)),
                };
                return Err(self.error(t.start, message));
            }
        };
        self.advance();
        self.push(node, t.start, &[])
    }

    fn parse_assignment(&mut self, left: NodeId, op: AssignOp) -> Result<NodeId, ScriptError> {
        let op_tok = self.advance();
        let key_offset = self.nodes[left as usize].offset as usize;
        let key = match &self.nodes[left as usize].node {
            Node::Name(name) => *name,
            _ => {
                return Err(self.error(
                    key_offset,
                    format!(
                        "the left side of '{}' must be a blackboard key, not an expression",
                        op.symbol()
                    ),
                ))
            }
        };
        let rhs = self.parse_expr(0)?;
        // `left` is a bare name node that is now replaced by the assignment; keep it out of read_names().
        let op_offset = u32::try_from(op_tok.start).unwrap_or(u32::MAX);
        self.nodes[left as usize].node = Node::Int(0);
        self.push(
            Node::Assign {
                op,
                key,
                rhs,
                op_offset,
            },
            key_offset,
            &[rhs],
        )
    }

    fn parse_ternary(&mut self, cond: NodeId) -> Result<NodeId, ScriptError> {
        let q = self.advance();
        let then = self.parse_expr(0)?;
        let colon = self.peek();
        if colon.tok != Tok::Colon {
            return Err(self.error(
                colon.start,
                format!(
                    "expected ':' in the conditional expression '? :', found {}",
                    self.describe(colon)
                ),
            ));
        }
        self.advance();
        let otherwise = self.parse_expr(BP_TERNARY)?;
        self.push(
            Node::Ternary { cond, then, otherwise },
            q.start,
            &[cond, then, otherwise],
        )
    }

    fn parse_comparison(&mut self, first: NodeId) -> Result<NodeId, ScriptError> {
        let mut rest = Vec::new();
        let mut children = vec![first];
        let offset = self.peek().start;
        while let Some(op) = comparison(self.peek().tok) {
            let t = self.advance();
            let operand = self.parse_expr(BP_COMPARISON + 1)?;
            rest.push((op, operand, u32::try_from(t.start).unwrap_or(u32::MAX)));
            children.push(operand);
        }
        self.push(
            Node::Compare {
                first,
                rest: rest.into_boxed_slice(),
            },
            offset,
            &children,
        )
    }
}

/// Parse a script into a [`Program`]. Errors carry the location: `script error at column 7: ...`.
pub fn parse(src: &str) -> Result<Program, ScriptError> {
    if u32::try_from(src.len()).is_err() {
        return Err(syntax(src, 0, "script too long".to_owned()));
    }
    parser(src)?.parse_all()
}

/// The parser of `src`, tokenized.
fn parser(src: &str) -> Result<Parser<'_>, ScriptError> {
    let tokens = tokenize(src)?;
    // At most one node per token: no regrowth while parsing.
    let n = tokens.len();
    Ok(Parser {
        src,
        tokens,
        pos: 0,
        nodes: Vec::with_capacity(n),
        depths: Vec::with_capacity(n),
        recursion: 0,
    })
}

/// Check that a script parses (what the XML loader reports as "bad script"), with the same
/// errors as [`parse`] but without building the program (what loading checks every script with).
pub fn validate(src: &str) -> Result<(), ScriptError> {
    validate_with(src, &mut ParseBuffers::default())
}

/// The working memory of [`validate_with`], kept between scripts so that checking many scripts
/// does not allocate per script.
#[derive(Default)]
pub(crate) struct ParseBuffers {
    tokens: Vec<Token>,
    nodes: Vec<Spanned>,
    depths: Vec<u16>,
    statements: Vec<NodeId>,
}

/// [`validate`] in reused buffers.
pub(crate) fn validate_with(src: &str, buffers: &mut ParseBuffers) -> Result<(), ScriptError> {
    if u32::try_from(src.len()).is_err() {
        return Err(syntax(src, 0, "script too long".to_owned()));
    }
    let mut tokens = std::mem::take(&mut buffers.tokens);
    tokens.clear();
    if let Err(e) = tokenize_into(src, &mut tokens) {
        buffers.tokens = tokens;
        return Err(e);
    }
    let mut nodes = std::mem::take(&mut buffers.nodes);
    let mut depths = std::mem::take(&mut buffers.depths);
    nodes.clear();
    depths.clear();
    let mut parser = Parser {
        src,
        tokens,
        pos: 0,
        nodes,
        depths,
        recursion: 0,
    };
    buffers.statements.clear();
    let r = parser.parse_statements(&mut buffers.statements);
    buffers.tokens = parser.tokens;
    buffers.nodes = parser.nodes;
    buffers.depths = parser.depths;
    r
}
