// The named registry: entries found by name, unknown names give nullptr, order is the
// order of registration (not alphabetical), names are unique, and the list macro builds
// one registry from one line per entry.
#include "util/named_registry.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace sliderlab::util {
namespace {

struct Shape {
  std::string name;
  int corners = 0;
};

Shape triangle() {
  return {"triangle", 3};
}
Shape circle() {
  return {"circle", 0};
}
Shape square() {
  return {"square", 4};
}

}  // namespace

// one registration line per shape, as friction models and observer functions do it
#define SLIDERLAB_TEST_SHAPES(X) \
  X(triangle)                    \
  X(circle)                      \
  X(square)

namespace {
SLIDERLAB_NAMED_REGISTRY(Shape, SLIDERLAB_TEST_SHAPES, shapes)

TEST(NamedRegistry, FindsEntriesByName) {
  const NamedRegistry<Shape>& registry = shapes();
  ASSERT_NE(registry.find("square"), nullptr);
  EXPECT_EQ(registry.find("square")->corners, 4);
  EXPECT_EQ(registry.find("circle")->corners, 0);
  EXPECT_EQ(registry.find("hexagon"), nullptr);
  EXPECT_EQ(registry.find(""), nullptr);
  EXPECT_EQ(registry.find("Square"), nullptr);  // names are exact
}

TEST(NamedRegistry, KeepsRegistrationOrder) {
  std::vector<std::string> order;
  for (const Shape& shape : shapes().entries()) order.push_back(shape.name);
  EXPECT_EQ(order, (std::vector<std::string>{"triangle", "circle", "square"}));
  EXPECT_EQ(shapes().names(), "triangle | circle | square");
  EXPECT_EQ(shapes().names(", "), "triangle, circle, square");
  EXPECT_EQ(&shapes(), &shapes());  // built once
}

TEST(NamedRegistry, PointersStayValid) {
  const Shape* square = shapes().find("square");
  EXPECT_EQ(square, &shapes().entries().back());
}

TEST(NamedRegistry, RejectsDuplicateAndEmptyNames) {
  NamedRegistry<Shape> registry = {{"a", 1}};
  EXPECT_THROW(registry.add({"a", 2}), std::logic_error);
  EXPECT_THROW(registry.add({"", 2}), std::logic_error);
  EXPECT_EQ(registry.entries().size(), 1u);
  EXPECT_EQ(registry.find("a")->corners, 1);
  registry.add({"b", 2});
  EXPECT_EQ(registry.names(), "a | b");
}

}  // namespace
}  // namespace sliderlab::util
