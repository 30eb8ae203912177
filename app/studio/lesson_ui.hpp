// The GUI side of the lessons: which lesson is open, its preset and caption, the slider
// values being edited, and the copy of what the lesson thread published last. The Lessons
// layout (lessons_panel.cpp) replaces the triaxial test's panels while a lesson is open.
#pragma once
#include <imgui.h>

#include <memory>
#include <string>
#include <vector>

#include "app/formats/lesson_files.hpp"
#include "app/studio/lesson_thread.hpp"
#include "engine/lessons/lesson.hpp"

namespace triax::studio {

class StudioApp;

struct LessonUi {
  bool active = false;  // the Lessons layout is shown
  int selected = 0;     // index in the catalog
  std::vector<LessonInfo> catalog;
  LessonPreset preset;
  LessonParameters edit;  // what the sliders edit; Start/Restart uses it
  std::shared_ptr<const LessonView> view;
  uint64_t reference_run = ~uint64_t{0};  // run whose first snapshot is the 3D reference
  std::string reference_phase;            // and the scene's colour phase it was taken in
  std::string message;
  // The 3D view's settings of the triaxial layout, restored on leaving.
  int saved_color = 0;
  bool saved_hud = true;
  float saved_zoom = 1;
};

// Opens the lesson `name` (its preset from assets/lessons) and starts it if `start`.
// Returns false (with a message in app.message) for an unknown name.
// `sets` are "key=value" overrides of the preset (the studio's --lesson-set).
bool open_lesson(StudioApp& app, const std::string& name, bool start,
                 const std::vector<std::string>& sets = {});
void close_lessons(StudioApp& app);
// The whole window while a lesson is open.
void draw_lessons_layout(StudioApp& app, ImVec2 display_size);
// The "Lessons" tab of the triaxial layout: the list, with a button to open each.
void draw_lessons_tab(StudioApp& app);

}  // namespace triax::studio
