/*
 * A fake facekit servo board for host tests: the real protocol core behind stdin/stdout.
 *
 * facekit.io.fake_device runs it on the master side of a pty, so the host's serial backend
 * talks to it through pyserial exactly as it would to the ESP32. Every SET_PULSES value it
 * receives and every change of its outputs is appended to the log file (if given):
 *     R <seq> <first> <v0> <v1> ...      raw pulse values received [us]
 *     O <ms> <out0> ... <out63>          outputs after a change [us, 0 = off]
 *     S <ms> <flags>                     status flags after a change
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "protocol_core.h"

static volatile sig_atomic_t stop = 0;

static void on_signal(int sig) {
    (void)sig;
    stop = 1;
}

static uint32_t now_ms(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint32_t)((uint64_t)ts.tv_sec * 1000u + (uint64_t)ts.tv_nsec / 1000000u);
}

static int write_all(int fd, const uint8_t *data, size_t length) {
    while (length) {
        ssize_t n = write(fd, data, length);
        if (n < 0) {
            if (errno == EINTR || errno == EAGAIN) continue;
            return -1;
        }
        data += n;
        length -= (size_t)n;
    }
    return 0;
}

int main(int argc, char **argv) {
    FILE *log = NULL;
    int channels = FK_DEFAULT_CHANNELS;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--log") == 0 && i + 1 < argc) {
            log = fopen(argv[++i], "a");
            if (!log) {
                perror("fk_device: cannot open log");
                return 2;
            }
        } else if (strcmp(argv[i], "--channels") == 0 && i + 1 < argc) {
            channels = atoi(argv[++i]);
        } else {
            fprintf(stderr, "usage: fk_device [--log FILE] [--channels N]\n");
            return 2;
        }
    }
    signal(SIGTERM, on_signal);
    signal(SIGINT, on_signal);
    signal(SIGPIPE, SIG_IGN);

    static fk_core_t core;
    if (channels < 1 || channels > (int)FK_MAX_CHANNELS) {
        fprintf(stderr, "fk_device: --channels must be 1..%u\n", FK_MAX_CHANNELS);
        return 2;
    }
    fk_core_init(&core, now_ms(), (uint8_t)channels);
    uint16_t last_out[FK_MAX_CHANNELS] = {0};
    uint8_t last_flags = 0;
    uint8_t input[256];
    uint8_t reply[FK_MAX_FRAME];

    while (!stop) {
        struct pollfd pfd = {0, POLLIN, 0};
        int ready = poll(&pfd, 1, 2);
        if (ready < 0 && errno != EINTR) break;
        if (ready > 0 && (pfd.revents & (POLLIN | POLLHUP | POLLERR))) {
            ssize_t n = read(0, input, sizeof input);
            if (n == 0) break;
            if (n < 0) {
                if (errno == EINTR || errno == EAGAIN) continue;
                if (errno == EIO) { /* pty slave not open yet (or closed): wait */
                    struct timespec pause = {0, 5000000};
                    nanosleep(&pause, NULL);
                    continue;
                }
                break;
            }
            for (ssize_t i = 0; i < n; i++) {
                uint16_t frames_before = core.frames_ok;
                size_t r = fk_core_feed(&core, input[i], now_ms(), reply, sizeof reply);
                if (log && core.frames_ok != frames_before && core.frame[3] == FK_MSG_SET_PULSES) {
                    const uint8_t *p = core.frame + FK_HEADER_SIZE;
                    fprintf(log, "R %u %u", (unsigned)(core.frame[4] | (core.frame[5] << 8)), p[0]);
                    for (unsigned c = 0; c < p[1]; c++) {
                        fprintf(log, " %u", (unsigned)(p[2 + 2 * c] | (p[3 + 2 * c] << 8)));
                    }
                    fputc('\n', log);
                }
                if (r && write_all(1, reply, r) < 0) stop = 1;
            }
        }
        uint32_t t = now_ms();
        fk_core_tick(&core, t);
        if (log) {
            int changed = 0;
            for (unsigned c = 0; c < FK_MAX_CHANNELS; c++) {
                uint16_t out = fk_core_output_us(&core, c);
                changed |= out != last_out[c];
                last_out[c] = out;
            }
            if (changed) {
                fprintf(log, "O %u", t);
                for (unsigned c = 0; c < FK_MAX_CHANNELS; c++) fprintf(log, " %u", last_out[c]);
                fputc('\n', log);
            }
            if (core.flags != last_flags) {
                fprintf(log, "S %u %u\n", t, core.flags);
                last_flags = core.flags;
            }
            fflush(log);
        }
    }
    if (log) fclose(log);
    return 0;
}
