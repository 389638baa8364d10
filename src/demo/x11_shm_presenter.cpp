#include "x11_shm_presenter.h"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "errors.h"

namespace illum {

struct X11ShmPresenter::X11 {
    Display* display = nullptr;
    Window window = 0;
    Visual* visual = nullptr;
    int depth = 0;
    GC gc = nullptr;
    XShmSegmentInfo segment{};
    XImage* image = nullptr;
    bool attached = false;
    bool sent = false;  // a frame is on its way: wait before writing the segment again
};

namespace {

// XShmAttach fails asynchronously (BadAccess where the server cannot reach
// the segment: a remote display), and Xlib's default handler ends the
// process: while attaching, errors are recorded instead.
bool attachFailed = false;
int recordError(Display*, XErrorEvent*) {
    attachFailed = true;
    return 0;
}

}  // namespace

std::unique_ptr<X11ShmPresenter> X11ShmPresenter::open(void* display, unsigned long window) {
    auto x = std::make_unique<X11>();
    x->display = static_cast<Display*>(display);
    x->window = window;
    int opcode, event, error;
    if (!x->display || !window) return nullptr;  // not an X11 window
    // With DRI3 the swapchain uses shared memory itself.
    if (XQueryExtension(x->display, "DRI3", &opcode, &event, &error)) return nullptr;
    if (!XShmQueryExtension(x->display)) return nullptr;
    XWindowAttributes attributes;
    if (!XGetWindowAttributes(x->display, window, &attributes)) return nullptr;
    // The frames are B8G8R8A8 in memory: a little-endian 32-bit pixel with red in bits 16-23.
    XVisualInfo wanted{};
    wanted.visualid = XVisualIDFromVisual(attributes.visual);
    int count = 0;
    XVisualInfo* info = XGetVisualInfo(x->display, VisualIDMask, &wanted, &count);
    bool bgrx = info && count > 0 && info->c_class == TrueColor && info->red_mask == 0xff0000 &&
                info->green_mask == 0xff00 && info->blue_mask == 0xff &&
                (attributes.depth == 24 || attributes.depth == 32);
    if (info) XFree(info);
    if (!bgrx) return nullptr;
    x->visual = attributes.visual;
    x->depth = attributes.depth;
    x->gc = XCreateGC(x->display, window, 0, nullptr);
    std::unique_ptr<X11ShmPresenter> presenter(new X11ShmPresenter(std::move(x)));
    try {
        presenter->resize(1, 1);  // whether the server can attach a segment of ours at all
    } catch (const Error&) {
        return nullptr;
    }
    return presenter;
}

X11ShmPresenter::X11ShmPresenter(std::unique_ptr<X11> x) : x_(std::move(x)) {}

X11ShmPresenter::~X11ShmPresenter() {
    release();
    XFreeGC(x_->display, x_->gc);
}

void X11ShmPresenter::release() {
    if (x_->attached) {
        XShmDetach(x_->display, &x_->segment);
        XSync(x_->display, False);  // the server lets go of the segment before it goes
        x_->attached = false;
    }
    if (x_->image) {
        x_->image->data = nullptr;  // the segment's, not Xlib's to free
        XDestroyImage(x_->image);
        x_->image = nullptr;
    }
    if (x_->segment.shmaddr) {
        shmdt(x_->segment.shmaddr);
        x_->segment.shmaddr = nullptr;
    }
    x_->sent = false;
}

void X11ShmPresenter::resize(uint32_t width, uint32_t height) {
    release();
    x_->image = XShmCreateImage(x_->display, x_->visual, unsigned(x_->depth), ZPixmap, nullptr,
                                &x_->segment, width, height);
    if (!x_->image || x_->image->bits_per_pixel != 32 || x_->image->byte_order != LSBFirst ||
        x_->image->bytes_per_line != int(width * 4)) {
        release();
        throw Error("X shared memory: no image of packed 32-bit pixels (try --shared-memory off)");
    }
    x_->segment.shmid = shmget(IPC_PRIVATE, size_t(width) * height * 4, IPC_CREAT | 0600);
    if (x_->segment.shmid < 0) {
        int why = errno;
        release();
        throw Error("X shared memory: cannot make a segment of " +
                    std::to_string(size_t(width) * height * 4) + " bytes: " + std::strerror(why) +
                    " (try --shared-memory off)");
    }
    void* mapped = shmat(x_->segment.shmid, nullptr, 0);
    // Marked for removal at once: it goes when both sides have let go, also if illum is killed.
    shmctl(x_->segment.shmid, IPC_RMID, nullptr);
    if (mapped == reinterpret_cast<void*>(-1)) {
        int why = errno;
        release();
        throw Error(std::string("X shared memory: cannot map the segment: ") + std::strerror(why));
    }
    x_->segment.shmaddr = x_->image->data = static_cast<char*>(mapped);
    x_->segment.readOnly = True;
    attachFailed = false;
    XErrorHandler previous = XSetErrorHandler(recordError);
    XShmAttach(x_->display, &x_->segment);
    XSync(x_->display, False);
    XSetErrorHandler(previous);
    if (attachFailed) {
        release();
        throw Error("the X server cannot attach illum's shared memory (a remote display?)");
    }
    x_->attached = true;
}

void X11ShmPresenter::show(const uint8_t* pixels) {
    // The server reads the segment while it handles the request: once a round
    // trip comes back, it is done with the last frame.
    if (x_->sent) XSync(x_->display, False);
    std::memcpy(x_->image->data, pixels,
                size_t(x_->image->bytes_per_line) * size_t(x_->image->height));
    XShmPutImage(x_->display, x_->window, x_->gc, x_->image, 0, 0, 0, 0, unsigned(x_->image->width),
                 unsigned(x_->image->height), False);
    XFlush(x_->display);
    x_->sent = true;
}

}  // namespace illum
