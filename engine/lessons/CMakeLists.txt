# The teaching scenes (`triax lesson`, the studio's Lessons panel): small worlds built and
# stepped through the engine's public API, each checked against a closed form.
add_library(triax_lessons STATIC
  # The lesson interface, its registry and the shared single-ball scene.
  lesson.cpp
  lesson_ball.cpp
  # What each lesson's picture shows besides its spheres (lesson_scene.hpp).
  lesson_scene_parts.cpp
  # One file per lesson.
  lesson_one_contact.cpp
  lesson_incline.cpp
  lesson_rolling_ball.cpp
  lesson_sandpile.cpp
  lesson_triaxial_rolling.cpp
  # What a lesson movie tells: phases, captions, checks reached.
  lesson_story.cpp)
target_link_libraries(triax_lessons PUBLIC triax_engine)
target_compile_features(triax_lessons PUBLIC cxx_std_20)
