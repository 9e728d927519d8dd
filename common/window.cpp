#include "window.hpp"

#include "backend.hpp"
#include "variants.hpp"

#include <GLFW/glfw3.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace gt {
namespace {

struct WindowState {
    const gt_demo *demo;
    Choices choices;
    bool changed = true;
};

std::string title(const gt_demo &demo, const Choices &choices) {
    std::string t = std::string("gltexlab ") + demo.name + " - ";
    for (int k = 0; k < demo.option_count; ++k)
        t += std::string(k ? "  " : "") + demo.options[k].name + "=" +
             demo.options[k].choices[choices[k]].label + " [" +
             static_cast<char>(std::toupper(demo.options[k].key)) + "]";
    return t;
}

void on_key(GLFWwindow *window, int key, int, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    auto *st = static_cast<WindowState *>(glfwGetWindowUserPointer(window));
    if (key == GLFW_KEY_ESCAPE || key == GLFW_KEY_Q) {
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        return;
    }
    for (int k = 0; k < st->demo->option_count; ++k) {
        if (std::toupper(st->demo->options[k].key) != key) continue; // GLFW letter keys: 'A'..'Z'
        cycle(*st->demo, st->choices, k, (mods & GLFW_MOD_SHIFT) ? -1 : 1);
        st->changed = true;
    }
}

void on_refresh(GLFWwindow *window) {
    static_cast<WindowState *>(glfwGetWindowUserPointer(window))->changed = true;
}

void on_glfw_error(int code, const char *text) {
    fprintf(stderr, "GLFW error 0x%x: %s\n", code, text);
}

} // namespace

int run_window(const gt_demo &demo, const Settings &s) {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit())
        throw std::runtime_error("cannot open a window (no display? DISPLAY is " +
                                 std::string(getenv("DISPLAY") ? getenv("DISPLAY") : "unset") +
                                 "); use --headless, or run under xvfb-run");
    WindowState st{&demo, default_choices(demo)};
    for (const auto &a : s.sets)
        apply_assignment(demo, st.choices, a, "--set");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_DEPTH_BITS, demo.needs_depth ? 24 : 0);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    const int w = s.width ? s.width : demo.width, h = s.height ? s.height : demo.height;
    GLFWwindow *window = glfwCreateWindow(w, h, title(demo, st.choices).c_str(), nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        throw std::runtime_error("GLFW could not create a GL 2.1 window");
    }
    glfwSetWindowUserPointer(window, &st);
    glfwSetKeyCallback(window, on_key);
    glfwSetWindowRefreshCallback(window, on_refresh);
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    if (demo.init) demo.init();
    printf("%s: %s\nkeys:", demo.name, demo.title);
    for (int k = 0; k < demo.option_count; ++k)
        printf(" %c %s,", std::toupper(demo.options[k].key), demo.options[k].name);
    printf(" Shift+key back, Esc quit\n");

    Image last;
    int frames = 0;
    double t_prev = glfwGetTime();
    while (!glfwWindowShouldClose(window)) {
        if (st.changed || demo.update) {
            if (st.changed) {
                glfwSetWindowTitle(window, title(demo, st.choices).c_str());
                printf("state: %s\n", describe(demo, st.choices).c_str());
                fflush(stdout);
            }
            st.changed = false;
            const double t = glfwGetTime();
            if (demo.update) demo.update(t - t_prev);
            t_prev = t;
            int fw = 0, fh = 0;
            glfwGetFramebufferSize(window, &fw, &fh);
            glViewport(0, 0, fw, fh);
            demo.draw(option_values(demo, st.choices).data(), fw, fh);
            if (!s.out.empty()) last = read_framebuffer(fw, fh); // the back buffer, as drawn
            glfwSwapBuffers(window);
            if (s.frames && ++frames >= s.frames) break;
        }
        // Nothing changes without input unless the demo animates: then don't redraw.
        if (demo.update)
            glfwPollEvents();
        else
            glfwWaitEvents();
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    if (!s.out.empty() && last.width) write_png(s.out, last);
    return 0;
}

} // namespace gt
