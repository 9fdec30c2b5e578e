// Fast DDS 2.14's DomainParticipantImpl::set_listener wait, as the ROS wheels build it
// (glibc 2.28, so no pthread_cond_clockwait: libstdc++'s condition_variable runs on
// system_clock), with a participant-listener callback in flight (issue 32, item 4;
// eProsima/Fast-DDS#6513). Not part of the package; build and run with
//
//     g++ -O2 -std=c++17 -pthread bench/set_listener_wait.cpp -o /tmp/wait && timeout 10 /tmp/wait
//
// It prints the deadline libstdc++ hands to pthread_cond_timedwait and what that returns,
// then never ends: the waiting thread keeps the mutex and the callback cannot finish.
#include <bits/c++config.h>
#undef _GLIBCXX_USE_PTHREAD_COND_CLOCKWAIT  // as on glibc 2.28 (manylinux_2_28)
#include <pthread.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>

using namespace std::chrono;

int main()
{
  setvbuf(stdout, nullptr, _IONBF, 0);
  // condition_variable::wait_until(steady_clock::time_point::max()) on a system_clock
  // condition variable: the steady deadline moved to the system clock overflows
  auto delta = steady_clock::time_point::max() - steady_clock::now();
  auto atime = system_clock::now() + duration_cast<system_clock::duration>(delta);
  auto s = time_point_cast<seconds>(atime);
  timespec ts{static_cast<time_t>(s.time_since_epoch().count()),
    static_cast<long>(duration_cast<nanoseconds>(atime - s).count())};
  pthread_mutex_t m = PTHREAD_MUTEX_INITIALIZER;
  pthread_cond_t c = PTHREAD_COND_INITIALIZER;
  pthread_mutex_lock(&m);
  int r = pthread_cond_timedwait(&c, &m, &ts);  // EINVAL at once: the mutex is kept
  pthread_mutex_unlock(&m);
  printf("deadline tv_sec=%ld tv_nsec=%ld: pthread_cond_timedwait returns %d (EINVAL %d)\n",
    static_cast<long>(ts.tv_sec), ts.tv_nsec, r, EINVAL);

  std::mutex mtx_gs;  // DomainParticipantImpl::mtx_gs_
  std::condition_variable cv_gs;
  int callback_counter = 1;  // one callback in flight (its Sentry counted it)
  std::thread callback([&] {
      std::this_thread::sleep_for(milliseconds(10));  // the callback's work
      {
        std::lock_guard<std::mutex> guard(mtx_gs);  // ~Sentry: never gets it
        --callback_counter;
      }
      cv_gs.notify_all();
    });
  std::unique_lock<std::mutex> lock(mtx_gs);  // set_listener(nullptr)
  cv_gs.wait_until(lock, steady_clock::time_point::max(), [&] {return callback_counter <= 0;});
  printf("set_listener returned (not on glibc 2.28 builds)\n");
  lock.unlock();
  callback.join();
}
