// SPDX-License-Identifier: Apache-2.0
// Video throughput benchmark [issue: video and speed]: on the frames of a rendered corridor
// sequence (omnicalib simulate sequence), times in the same run
//   - decoding + cv::Canny per frame (the floor any edge-based detector pays),
//   - decoding + LineImageDetector::detect with 1 and with 2 threads, one after the other in one
//     thread (one detector reused, with the r_vl prior of the previous frames and the valid area
//     of the first frame, as omnicalib video uses them),
//   - the same with decoding on its own thread, a few frames ahead (what omnicalib video does),
// and prints frames per second, the ratio to decode + Canny, and the peak RSS.
//
//   bench_video FRAMES_PATTERN MODEL [MAX_FRAMES]      e.g. bench_video seq/frames/%04d.png
//   equiangular
#include <sys/resource.h>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines.hpp>
#include <string>
#include <thread>
#include <vector>

static double seconds() {
    return static_cast<double>(cv::getTickCount()) / cv::getTickFrequency();
}

static long peakRssKb() {
    rusage u;
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

static std::vector<std::string> framePaths(const std::string& pattern, int maxFrames) {
    std::vector<std::string> paths;
    for (int i = 0; i < maxFrames; ++i) {
        const std::string p = cv::format(pattern.c_str(), i);
        if (!cv::haveImageReader(p)) break;
        paths.push_back(p);
    }
    return paths;
}

//! Decodes the frames on its own thread, at most kAhead frames ahead of the consumer.
class Prefetcher {
  public:
    explicit Prefetcher(const std::vector<std::string>& paths)
        : paths_(paths), worker_([this] { run(); }) {}
    ~Prefetcher() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
        }
        changed_.notify_all();
        worker_.join();
    }
    //! The next frame in order (empty when the decoding failed).
    cv::Mat next() {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [this] { return !queue_.empty(); });
        cv::Mat img = queue_.front();
        queue_.pop_front();
        changed_.notify_all();
        return img;
    }

  private:
    static const size_t kAhead = 4;
    void run() {
        for (const std::string& p : paths_) {
            cv::Mat img = cv::imread(p, cv::IMREAD_GRAYSCALE);
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait(lock, [this] { return stop_ || queue_.size() < kAhead; });
            if (stop_) return;
            queue_.push_back(img);
            changed_.notify_all();
        }
    }
    const std::vector<std::string>& paths_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<cv::Mat> queue_;
    bool stop_ = false;
    std::thread worker_;
};

struct RunStats {
    double secondsPerFrame = 0;
    int found = 0;
};

/** Detection over every frame with one detector, the r_vl prior of the last 15 frames (+-15 %)
    and the valid area of the first frame with line-images reused as the mask, as omnicalib video
    runs it (the principal point of omnicalib simulate: (w/2, h/2)). @p pipelined decodes on a
   second thread. */
static RunStats runDetection(const std::vector<std::string>& paths, int model, int threads,
                             bool pipelined) {
    using namespace cv::omnilines;
    cv::setNumThreads(threads);
    cv::Ptr<LineImageDetector> det = LineImageDetector::create();
    std::vector<double> rvls;
    cv::Mat area;
    RunStats st;
    const double t0 = seconds();
    std::unique_ptr<Prefetcher> prefetch(pipelined ? new Prefetcher(paths) : nullptr);
    for (const std::string& p : paths) {
        const cv::Mat img = prefetch ? prefetch->next() : cv::imread(p, cv::IMREAD_GRAYSCALE);
        if (img.empty()) continue;
        LineImageDetector::Params params = det->getParams();
        if (rvls.size() >= 3) {
            std::vector<double> recent(rvls.end() - std::min<size_t>(rvls.size(), 15), rvls.end());
            std::nth_element(recent.begin(), recent.begin() + recent.size() / 2, recent.end());
            params.rvlMin = 0.85 * recent[recent.size() / 2];
            params.rvlMax = 1.15 * recent[recent.size() / 2];
        }
        det->setParams(params);
        DetectionResult r;
        det->detect(img, model, cv::Point2d(img.cols / 2.0, img.rows / 2.0), r,
                    area.empty() ? cv::noArray() : cv::InputArray(area));
        if (r.found()) {
            ++st.found;
            rvls.push_back(r.rvl);
            if (area.empty()) det->getValidArea(area);
        }
    }
    st.secondsPerFrame = (seconds() - t0) / paths.size();
    return st;
}

int main(int argc, char** argv) {
    using namespace cv::omnilines;
    if (argc < 3) {
        std::fprintf(stderr, "usage: bench_video FRAMES_PATTERN MODEL [MAX_FRAMES]\n");
        return 2;
    }
    const int model = cameraModelFromName(argv[2]);
    const int maxFrames = argc > 3 ? std::atoi(argv[3]) : 300;
    const std::vector<std::string> paths = framePaths(argv[1], maxFrames);
    if (paths.empty()) {
        std::fprintf(stderr, "no frames match %s\n", argv[1]);
        return 2;
    }
    const long rssStart = peakRssKb();
    // decode + Canny
    cv::setNumThreads(1);
    double t0 = seconds();
    cv::Mat edges;
    cv::Size size;
    for (const std::string& p : paths) {
        const cv::Mat img = cv::imread(p, cv::IMREAD_GRAYSCALE);
        size = img.size();
        cv::Canny(img, edges, 20, 40);
    }
    const double cannyTime = (seconds() - t0) / paths.size();
    std::printf("frames: %zu of %dx%d (%s)\n", paths.size(), size.width, size.height, argv[1]);
    std::printf("decode + Canny           : %7.2f ms/frame  %7.1f fps\n", 1e3 * cannyTime,
                1 / cannyTime);
    for (bool pipelined : {false, true})
        for (int threads : {1, 2}) {
            const RunStats st = runDetection(paths, model, threads, pipelined);
            std::printf(
                "decode %s + detect, %d thread%s: %7.2f ms/frame  %7.1f fps  %.1fx "
                "decode+Canny  (%d/%zu frames with line-images)\n",
                pipelined ? "ahead" : "then ", threads, threads > 1 ? "s" : " ",
                1e3 * st.secondsPerFrame, 1 / st.secondsPerFrame, st.secondsPerFrame / cannyTime,
                st.found, paths.size());
        }
    std::printf("peak RSS: %.1f MiB (%.1f MiB before the runs)\n", peakRssKb() / 1024.0,
                rssStart / 1024.0);
    return 0;
}
