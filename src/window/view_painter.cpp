#include "window/view_painter.h"

#include <vector>

namespace raycast {

void ViewPainter::paint(const ViewerView& view) {
  if (!view.drawable) return;  // Mesa would crash drawing into it: the window is being shrunk
  if (view.image && (!uploaded_ || view.image_version != uploaded_version_)) {
    display_.set_image(view.image->width, view.image->height, view.image->values);
    uploaded_version_ = view.image_version;
    uploaded_ = true;
  }
  // v's boxes under the inspector's lines, which are about one ray and drawn last.
  std::vector<const LineSet*> lines;
  if (view.boxes) lines.push_back(view.boxes);
  if (view.inspection)
    for (const LineSet& set : *view.inspection) lines.push_back(&set);
  display_.draw(view.width, view.height, view.picture_height, view.layout, lines, view.picture_brightness);
}

}  // namespace raycast
