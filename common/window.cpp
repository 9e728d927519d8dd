#define GL_GLEXT_PROTOTYPES // before any header includes GL/gl.h
#include "window.hpp"

#include "backend.hpp"
#include "gl_checks.hpp"
#include "notes.hpp"
#include "overlay.hpp"
#include "ref/gl_tokens.hpp"
#include "reference_views.hpp"
#include "shader_watch.hpp"
#include "variants.hpp"
#include "verify.hpp"
#include "view.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gt {
namespace {

// How often the window looks at the shader files (stat of two files: cheap).
constexpr double kShaderPollSeconds = 0.25;

// What the window shows (key V): the GL render, or the reference beside it.
enum class View { gl, ideal, difference, mask };
constexpr int kViewCount = 4;
const char *view_name(View v) {
    switch (v) {
    case View::gl:
        return "GL render";
    case View::ideal:
        return "reference ideal";
    case View::difference:
        return "|GL - ideal| x16";
    case View::mask:
        return "red: outside the bound";
    }
    return "";
}

struct WindowState {
    const gt_demo *demo = nullptr;
    Choices choices;
    int selected = 0; // the option the arrow keys and +/- change
    bool changed = true;
    bool overlay = true;
    bool paused = false;
    bool screenshot = false;
    View view = View::gl;
    gt_view orbit = kInitialView;
    bool dragging = false;
    double drag_x = 0, drag_y = 0;
    std::string status;       // the last thing the window did: a screenshot written, a GL error
    std::string shader_error; // the log of a broken shader edit (the last good one runs)
    std::vector<std::string> init_notes, frame_notes; // gt_note lines of init(), the last draw()
};

std::string title(const gt_demo &demo, const Choices &choices) {
    std::string t = std::string("gltexlab ") + demo.name + " - ";
    for (int k = 0; k < demo.option_count; ++k)
        t += std::string(k ? "  " : "") + demo.options[k].name + "=" +
             value_label(demo.options[k], choices[k]) + " [" +
             static_cast<char>(std::toupper(demo.options[k].key)) + "]";
    return t;
}

// "GL_TEXTURE_WRAP_S/T = GL_MIRRORED_REPEAT" or "GL_TEXTURE_LOD_BIAS = 0.25".
std::string option_line(const gt_demo &demo, const Choices &choices, int k) {
    const gt_option &o = demo.options[k];
    const std::string value =
        is_number(o) ? value_label(o, choices[k]) : ref::token_name(o.choices[choices[k]].gl);
    std::string line = std::string("[") + static_cast<char>(std::toupper(o.key)) + "] " + o.param +
                       " = " + (value.rfind("0x", 0) == 0 ? value_label(o, choices[k]) : value);
    if (is_number(o)) line += "  (Up/Down)";
    return line;
}

void on_key(GLFWwindow *window, int key, int, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    auto *st = static_cast<WindowState *>(glfwGetWindowUserPointer(window));
    const gt_demo &demo = *st->demo;
    const int back = (mods & GLFW_MOD_SHIFT) ? -1 : 1;
    st->changed = true;
    switch (key) {
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        return;
    case GLFW_KEY_H:
        st->overlay = !st->overlay;
        return;
    case GLFW_KEY_V:
        st->view = static_cast<View>((static_cast<int>(st->view) + back + kViewCount) % kViewCount);
        return;
    case GLFW_KEY_R: // the options, the orbit and the animation: frame 1 again
        st->choices = default_choices(demo);
        st->orbit = kInitialView;
        if (demo.reset) demo.reset();
        return;
    case GLFW_KEY_P:
        st->screenshot = true;
        return;
    case GLFW_KEY_SPACE:
        st->paused = !st->paused;
        return;
    case GLFW_KEY_TAB:
        if (demo.option_count)
            st->selected = (st->selected + back + demo.option_count) % demo.option_count;
        return;
    case GLFW_KEY_UP:
    case GLFW_KEY_RIGHT:
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
        if (demo.option_count) cycle(demo, st->choices, st->selected, 1);
        return;
    case GLFW_KEY_DOWN:
    case GLFW_KEY_LEFT:
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
        if (demo.option_count) cycle(demo, st->choices, st->selected, -1);
        return;
    default:
        break;
    }
    st->changed = false;
    for (int k = 0; k < demo.option_count; ++k) {
        if (std::toupper(demo.options[k].key) != key) continue; // GLFW letter keys: 'A'..'Z'
        cycle(demo, st->choices, k, back);
        st->selected = k;
        st->changed = true;
    }
}

void on_mouse_button(GLFWwindow *window, int button, int action, int) {
    auto *st = static_cast<WindowState *>(glfwGetWindowUserPointer(window));
    if (button != GLFW_MOUSE_BUTTON_LEFT || !st->demo->orbit) return;
    st->dragging = action == GLFW_PRESS;
    glfwGetCursorPos(window, &st->drag_x, &st->drag_y);
}

void on_cursor(GLFWwindow *window, double x, double y) {
    auto *st = static_cast<WindowState *>(glfwGetWindowUserPointer(window));
    if (!st->dragging) return;
    st->orbit.yaw += 0.5 * (x - st->drag_x); // half a degree a pixel
    st->orbit.pitch = std::clamp(st->orbit.pitch + 0.5 * (y - st->drag_y), -89.0, 89.0);
    st->drag_x = x;
    st->drag_y = y;
    st->changed = true;
}

void on_scroll(GLFWwindow *window, double, double dy) {
    auto *st = static_cast<WindowState *>(glfwGetWindowUserPointer(window));
    if (!st->demo->orbit) return;
    st->orbit.zoom = std::clamp(st->orbit.zoom * (dy > 0 ? 1.1 : 1.0 / 1.1), 0.25, 4.0);
    st->changed = true;
}

void on_refresh(GLFWwindow *window) {
    static_cast<WindowState *>(glfwGetWindowUserPointer(window))->changed = true;
}

void on_glfw_error(int code, const char *text) {
    fprintf(stderr, "GLFW error 0x%x: %s\n", code, text);
}

// The largest width x height rectangle of the demo's aspect inside the framebuffer, centred:
// resizing the window letterboxes instead of stretching.
struct Frame {
    int x, y, width, height;
};
Frame fit(int fw, int fh, int aspect_w, int aspect_h) {
    int w = fw, h = static_cast<int>(static_cast<long>(fw) * aspect_h / aspect_w);
    if (h > fh) {
        h = fh;
        w = static_cast<int>(static_cast<long>(fh) * aspect_w / aspect_h);
    }
    w = std::max(w, 1);
    h = std::max(h, 1);
    return {(fw - w) / 2, (fh - h) / 2, w, h};
}

// The reference's image for view v of the frame just rendered; *summary says how it compares.
Image reference_view(const gt_demo &demo, const Choices &choices, View v, const Image &render,
                     std::string *summary) {
    std::string error;
    auto expect = make_expectation(demo, option_values(demo, choices), render.width, render.height,
                                   gl_renderer().substr(0, gl_renderer().find(' ')), &error);
    if (!expect) {
        *summary = error;
        return render;
    }
    Image mask;
    const Verdict verdict = verify(expect->impl, render, v == View::mask ? &mask : nullptr);
    char text[160];
    snprintf(text, sizeof text, "max error %.2f/255, %ld pixels outside the bound",
             verdict.max_error, verdict.outside);
    *summary = text;
    if (v == View::ideal) return ideal_image(expect->impl);
    if (v == View::difference) return amplified_difference(expect->impl, render);
    return mask;
}

void draw_image(const Image &image, const Frame &f) {
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glWindowPos2i(f.x, f.y);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glDrawPixels(image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    glPopAttrib();
}

// A broken shader edit's log, highlighted: shown even with the overlay hidden (H), since the
// frame alone would not say that the edit was refused.
std::vector<OverlayLine> shader_error_lines(const WindowState &st) {
    std::vector<OverlayLine> lines;
    if (st.shader_error.empty()) return lines;
    lines.push_back({"shader error (the last good program keeps running):", true});
    std::istringstream log(st.shader_error);
    for (std::string line; std::getline(log, line);)
        lines.push_back({"  " + line, true});
    return lines;
}

std::vector<OverlayLine> overlay_lines(const gt_demo &demo, const WindowState &st,
                                       const std::string &comparison) {
    std::vector<OverlayLine> lines{{demo.title, false}};
    for (int k = 0; k < demo.option_count; ++k)
        lines.push_back({option_line(demo, st.choices, k), k == st.selected});
    std::vector<std::string> notes = st.init_notes;
    add_distinct(notes, st.frame_notes);
    for (const auto &n : notes)
        lines.push_back({n, false});
    lines.push_back({std::string("[V] view: ") + view_name(st.view), false});
    if (st.view != View::gl) lines.push_back({"  " + comparison, false});
    if (st.paused) lines.push_back({"paused (Space)", true});
    if (!st.status.empty()) lines.push_back({st.status, false});
    for (const auto &l : shader_error_lines(st))
        lines.push_back(l);
    lines.push_back({std::string("H overlay  R reset  P screenshot") +
                         (demo.update ? "  Space pause" : "") + (demo.orbit ? "  drag/wheel" : "") +
                         "  Q quit",
                     false});
    return lines;
}

} // namespace

int run_window(const gt_demo &demo, const Settings &s) {
    // Under xvfb-run a bad GALLIUM_DRIVER reaches the X server too, which then only says "GLX
    // extension not found": name the variable first. (The renderer is not checked: a student's
    // GPU is welcome.)
    check_gallium_driver();
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit())
        throw std::runtime_error("cannot open a window (no display? DISPLAY is " +
                                 std::string(getenv("DISPLAY") ? getenv("DISPLAY") : "unset") +
                                 "); use --headless, or run under xvfb-run");
    WindowState st;
    st.demo = &demo;
    st.choices = default_choices(demo);
    for (const auto &a : s.sets)
        apply_assignment(demo, st.choices, a, "--set");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_DEPTH_BITS, 0); // the frame's FBO has the depth buffer, if any
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    const int w = s.width ? s.width : demo.width, h = s.height ? s.height : demo.height;
    GLFWwindow *window = glfwCreateWindow(w, h, title(demo, st.choices).c_str(), nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        throw std::runtime_error("GLFW could not create a GL 2.1 window");
    }
    glfwSetWindowUserPointer(window, &st);
    glfwSetKeyCallback(window, on_key);
    glfwSetMouseButtonCallback(window, on_mouse_button);
    glfwSetCursorPosCallback(window, on_cursor);
    glfwSetScrollCallback(window, on_scroll);
    glfwSetWindowRefreshCallback(window, on_refresh);
    glfwMakeContextCurrent(window);
    glfwSwapInterval(s.frame_times.empty() ? 1 : 0);
    check_requirements(demo);
    // Every frame is drawn into an FBO like the headless ones (so it rasterizes exactly as they
    // do: Mesa draws window-system framebuffers upside down, with other rounding), then copied
    // to the window; the reference views and the overlay go on top of the copy.
    auto frame = std::make_unique<OffscreenFramebuffer>(demo.needs_depth != 0);
    {
        int fw = 0, fh = 0;
        glfwGetFramebufferSize(window, &fw, &fh);
        const Frame f = fit(fw, fh, w, h);
        frame->resize(f.width,
                      f.height); // bound before init(): a render-to-texture demo binds it back
    }
    GlErrorLog errors;
    if (demo.init) {
        NoteCapture capture(st.init_notes);
        demo.init();
    }
    if (demo.reset) demo.reset(); // the first frame is headless frame 1
    st.paused = s.paused;
    st.status = errors.take("init()");
    printf("%s: %s\nkeys:", demo.name, demo.title);
    for (int k = 0; k < demo.option_count; ++k)
        printf(" %c %s,", std::toupper(demo.options[k].key), demo.options[k].name);
    printf(" Shift+key back, Up/Down/Tab numbers, H overlay, V view, R reset, P screenshot, "
           "Esc/Q quit\n");
    for (const auto &n : st.init_notes)
        printf("note: %s\n", n.c_str());

    Image last;
    std::string comparison, shown_overlay, shown_state;
    int frames = 0;
    double t_prev = glfwGetTime(), last_poll = t_prev;
    std::vector<double> frame_ms; // --frame-times: swap to swap
    double t_swap = t_prev;
    bool was_animating = false;
    while (!glfwWindowShouldClose(window)) {
        const bool animate = demo.update && !st.paused;
        // --frames N counts drawn frames: a static demo is redrawn until it has N.
        if (st.changed || animate || (s.frames && frames < s.frames)) {
            const std::string state = describe(demo, st.choices);
            if (state != shown_state) { // printed once per state: the window tests wait for it
                glfwSetWindowTitle(window, title(demo, st.choices).c_str());
                printf("state: %s\n", state.c_str());
                fflush(stdout);
                shown_state = state;
            }
            st.changed = false;
            // Time passes for the animation only while it runs: resuming after a pause
            // steps from where it stopped.
            const double t = glfwGetTime();
            if (animate && was_animating) demo.update(t - t_prev);
            t_prev = t;
            was_animating = animate;
            set_current_view(demo.orbit ? st.orbit : kInitialView);
            int fw = 0, fh = 0;
            glfwGetFramebufferSize(window, &fw, &fh);
            const Frame f = fit(fw, fh, w, h);
            frame->resize(f.width, f.height);
            glViewport(0, 0, f.width, f.height);
            st.frame_notes.clear();
            {
                NoteCapture capture(st.frame_notes);
                demo.draw(option_values(demo, st.choices).data(), f.width, f.height);
            }
            const std::string gl_error = errors.take("draw()");
            if (!gl_error.empty()) {
                st.status = gl_error;
                fprintf(stderr, "%s: %s\n", demo.name, gl_error.c_str());
            }
            const bool need_frame = !s.out.empty() || st.screenshot || st.view != View::gl;
            if (need_frame) last = frame->read_pixels();
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glDisable(GL_SCISSOR_TEST);
            glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT); // the letterbox bars
            frame->blit_to(0, f.x, f.y, f.width, f.height);
            if (st.view != View::gl)
                draw_image(reference_view(demo, st.choices, st.view, last, &comparison), f);
            if (st.screenshot) {
                st.screenshot = false;
                const std::string dir = s.out_dir.empty() ? std::string(".") : s.out_dir;
                const std::string path =
                    dir + "/" + demo.name + "_" + file_stem(demo, st.choices) + ".png";
                try {
                    write_png(path, last);
                    st.status = "wrote " + path;
                } catch (const std::exception &e) {
                    st.status = e.what();
                }
                printf("%s\n", st.status.c_str());
                fflush(stdout);
            }
            std::string text = "(hidden: H shows it)";
            const auto error_lines = shader_error_lines(st);
            if (st.overlay && demo.inset) {
                glPushAttrib(GL_ALL_ATTRIB_BITS);
                glViewport(f.x, f.y, f.width, f.height);
                demo.inset(option_values(demo, st.choices).data(), f.width, f.height);
                glPopAttrib();
            }
            if (st.overlay) {
                const auto lines = overlay_lines(demo, st, comparison);
                draw_overlay(lines, fw, fh);
                text.clear();
                for (const auto &l : lines)
                    text += (text.empty() ? "" : " | ") + l.text;
            } else if (!error_lines.empty()) {
                draw_overlay(error_lines, fw, fh);
                for (const auto &l : error_lines)
                    text += " | " + l.text;
            }
            if (text != shown_overlay) { // on stdout too: what the student reads, for the tests
                printf("overlay: %s\n", text.c_str());
                fflush(stdout);
                shown_overlay = text;
            }
            glfwSwapBuffers(window);
            if (!s.frame_times.empty()) {
                glFinish(); // the frame is on the screen before its time is taken
                const double now = glfwGetTime();
                frame_ms.push_back(1e3 * (now - t_swap));
                t_swap = now;
            }
            frame->bind(); // the demo's next draw() finds its framebuffer bound, as headless
            ++frames;
            if (s.frames && frames >= s.frames) break;
        }
        // Nothing changes without input unless the demo animates: then don't redraw. With
        // shaders loaded, their files are polled 4 times a second: an edit shows within 0.25 s
        // plus a compile.
        if (animate || (s.frames && frames < s.frames))
            glfwPollEvents();
        else if (shaders_watched())
            glfwWaitEventsTimeout(kShaderPollSeconds);
        else
            glfwWaitEvents();
        if (shaders_watched() && glfwGetTime() - last_poll >= kShaderPollSeconds) {
            last_poll = glfwGetTime();
            const ShaderReload r = reload_changed_shaders();
            if (r.changed) {
                st.changed = true;
                for (const auto &done : r.reloaded)
                    printf("shader reloaded: %s\n", done.c_str());
                if (!r.error.empty()) {
                    printf("shader error: %s\n", r.error.substr(0, r.error.find('\n')).c_str());
                    fprintf(stderr, "%s\n", r.error.c_str());
                } else if (!st.shader_error.empty()) {
                    printf("shader error cleared\n");
                }
                fflush(stdout);
                st.shader_error = r.error;
                // The driver's debug output repeats a compile log as a message: shown above
                // already. Anything else is a GL error of the reload itself.
                const std::string gl_error = errors.take("shader reload");
                if (!gl_error.empty() && r.error.empty()) st.status = gl_error;
            }
        }
    }
    frame.reset(); // its GL objects go before the context does
    glfwDestroyWindow(window);
    glfwTerminate();
    if (!s.out.empty() && last.width) write_png(s.out, last);
    if (!s.frame_times.empty()) {
        FILE *f = fopen(s.frame_times.c_str(), "w");
        if (!f) throw std::runtime_error("--frame-times " + s.frame_times + ": cannot write it");
        fprintf(f, "demo,frame,width,height,ms\n");
        for (size_t k = 0; k < frame_ms.size(); ++k)
            fprintf(f, "%s,%zu,%d,%d,%.3f\n", demo.name, k + 1, w, h, frame_ms[k]);
        if (fclose(f) != 0)
            throw std::runtime_error("--frame-times " + s.frame_times + ": write failed");
    }
    return 0;
}

} // namespace gt
