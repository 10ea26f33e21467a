#include "hexdual/flip/flip_recipe.h"

#include <cctype>
#include <stdexcept>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/ops/operation_call.h"

namespace hexdual {

namespace {

struct OperationArity {
  std::string_view name;
  std::size_t entities;  // 0: the patch form
  RecipeEntity::Kind kind;
};
constexpr OperationArity operation_arities[] = {
    {"ap", 1, RecipeEntity::Kind::quad},       {"ap-inverse", 1, RecipeEntity::Kind::hex},
    {"fs", 1, RecipeEntity::Kind::quad},       {"fs-inverse", 1, RecipeEntity::Kind::quad},
    {"oc", 2, RecipeEntity::Kind::quad},       {"oc-inverse", 2, RecipeEntity::Kind::quad},
    {"oc-patch", 0, RecipeEntity::Kind::quad},
};

const OperationArity* find_arity(std::string_view name) {
  for (const OperationArity& a : operation_arities)
    if (a.name == name) return &a;
  return nullptr;
}

[[noreturn]] void fail(std::size_t line, const std::string& message) { throw ScriptError(line, message); }

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Splits a step line into words, keeping "quad(v1 v2 v3 v4):boundary" together.
std::vector<std::string> tokens(std::string_view text, std::size_t line) {
  std::vector<std::string> result;
  std::string current;
  int depth = 0;
  for (char c : text) {
    if (c == '(') ++depth;
    if (c == ')' && --depth < 0) fail(line, "a ')' without '('");
    if (depth == 0 && std::isspace(static_cast<unsigned char>(c))) {
      if (!current.empty()) result.push_back(std::move(current));
      current.clear();
      continue;
    }
    current += c;
  }
  if (depth != 0) fail(line, "a '(' without ')'");
  if (!current.empty()) result.push_back(std::move(current));
  return result;
}

RecipeEntity parse_entity(const std::string& token, std::size_t line) {
  RecipeEntity entity;
  const std::size_t open = token.find('(');
  const std::size_t close = token.find(')');
  if (open == std::string::npos || close == std::string::npos || close < open)
    fail(line, "'" + token + "' is not an entity such as quad(v1 v2 v3 v4) or hex(v1 ... v8)");
  const std::string_view kind = std::string_view(token).substr(0, open);
  if (kind == "quad") entity.kind = RecipeEntity::Kind::quad;
  else if (kind == "hex") entity.kind = RecipeEntity::Kind::hex;
  else fail(line, "'" + token + "': unknown entity kind '" + std::string(kind) + "' (quad or hex)");
  std::string name;
  for (char c : std::string_view(token).substr(open + 1, close - open - 1)) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!name.empty()) entity.vertices.push_back(std::move(name));
      name.clear();
    } else {
      name += c;
    }
  }
  if (!name.empty()) entity.vertices.push_back(std::move(name));
  const std::size_t expected = entity.kind == RecipeEntity::Kind::quad ? 4 : 8;
  if (entity.vertices.size() != expected)
    fail(line, "'" + token + "' names " + std::to_string(entity.vertices.size()) + " vertices, not " +
                   std::to_string(expected));
  for (const std::string& v : entity.vertices)
    if (v.size() < 2 || (v[0] != 'v' && v[0] != 'n') ||
        v.find_first_not_of("0123456789", 1) != std::string::npos)
      fail(line, "'" + token + "': '" + v + "' is not a vertex name (v1, v2, ... or n1, n2, ...)");
  const std::string_view where = std::string_view(token).substr(close + 1);
  if (where.empty()) entity.where = RecipeEntity::Where::any;
  else if (where == ":boundary") entity.where = RecipeEntity::Where::boundary;
  else if (where == ":interior") entity.where = RecipeEntity::Where::interior;
  else fail(line, "'" + token + "': unknown qualifier '" + std::string(where) + "' (:boundary or :interior)");
  if (entity.where != RecipeEntity::Where::any && entity.kind == RecipeEntity::Kind::hex)
    fail(line, "'" + token + "': only a quad can be :boundary or :interior");
  return entity;
}

RecipeStep parse_step(std::string_view text, std::size_t line) {
  const std::vector<std::string> words = tokens(text, line);
  RecipeStep step;
  step.line = line;
  step.operation = words.front();
  const OperationArity* arity = find_arity(step.operation);
  if (arity == nullptr) fail(line, "unknown operation '" + step.operation + "'");
  bool slash = false;
  for (std::size_t i = 1; i < words.size(); ++i) {
    if (words[i] == "/") {
      if (arity->entities != 0 || slash) fail(line, "'/' only separates the two groups of one oc-patch");
      slash = true;
      step.kept_count = step.entities.size();
      continue;
    }
    step.entities.push_back(parse_entity(words[i], line));
  }
  for (const RecipeEntity& e : step.entities)
    if (e.kind != arity->kind)
      fail(line, step.operation + " takes " + (arity->kind == RecipeEntity::Kind::quad ? "quads" : "a hex"));
  if (arity->entities == 0) {
    if (!slash || step.kept_count == 0 || step.kept_count == step.entities.size())
      fail(line, "oc-patch takes two non-empty groups of quads separated by '/'");
  } else if (step.entities.size() != arity->entities) {
    fail(line, step.operation + " takes " + std::to_string(arity->entities) + " entities, not " +
                   std::to_string(step.entities.size()));
  }
  return step;
}

std::string format_entity(const RecipeEntity& entity) {
  std::string text = entity.kind == RecipeEntity::Kind::quad ? "quad(" : "hex(";
  for (std::size_t i = 0; i < entity.vertices.size(); ++i) text += (i ? " " : "") + entity.vertices[i];
  text += ")";
  if (entity.where == RecipeEntity::Where::boundary) text += ":boundary";
  if (entity.where == RecipeEntity::Where::interior) text += ":interior";
  return text;
}

}  // namespace

FlipRecipe parse_flip_recipe(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // a UTF-8 byte order mark
  FlipRecipe recipe;
  bool have_from = false;
  std::size_t line = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string_view row = text.substr(start, end - start);
    start = end + 1;
    ++line;
    const std::size_t hash = row.find('#');
    if (!have_from && hash != std::string_view::npos && trim(row.substr(0, hash)).empty()) {
      recipe.comment += std::string(trim(row.substr(hash + 1))) + "\n";
      continue;
    }
    row = trim(hash == std::string_view::npos ? row : row.substr(0, hash));
    if (row.empty()) continue;
    if (!have_from) {
      if (row.substr(0, 5) != "from ") fail(line, "a recipe starts with 'from SIDE'");
      recipe.from = std::string(trim(row.substr(5)));
      try {
        (void)bern_flip_other_side(recipe.from);
      } catch (const std::invalid_argument& error) {
        fail(line, error.what());
      }
      have_from = true;
      continue;
    }
    recipe.steps.push_back(parse_step(row, line));
  }
  if (!have_from) fail(line, "no 'from SIDE' line");
  return recipe;
}

std::string format_recipe_step(const RecipeStep& step) {
  std::string text = step.operation;
  for (std::size_t i = 0; i < step.entities.size(); ++i) {
    if (step.operation == "oc-patch" && i == step.kept_count) text += " /";
    text += " " + format_entity(step.entities[i]);
  }
  return text;
}

std::string format_flip_recipe(const FlipRecipe& recipe) {
  std::string text;
  std::size_t start = 0;
  while (start < recipe.comment.size()) {
    const std::size_t end = std::min(recipe.comment.find('\n', start), recipe.comment.size());
    text += "# " + recipe.comment.substr(start, end - start) + "\n";
    start = end + 1;
  }
  text += "from " + recipe.from + "\n";
  for (const RecipeStep& step : recipe.steps) text += format_recipe_step(step) + "\n";
  return text;
}

}  // namespace hexdual
