/* Host unit tests of the protocol core (compiled with gcc by tests/test_firmware.py). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "protocol_core.h"

static int failures = 0;
static int checks = 0;

#define CHECK(cond)                                                        \
    do {                                                                   \
        checks++;                                                          \
        if (!(cond)) {                                                     \
            failures++;                                                    \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
        }                                                                  \
    } while (0)

static uint8_t reply[FK_MAX_FRAME];
static size_t reply_length;

/* Feed a whole frame; keeps the last reply. */
static void send(fk_core_t *core, uint8_t type, uint16_t seq, const uint8_t *payload,
                 uint16_t length, uint32_t now) {
    uint8_t frame[FK_MAX_FRAME];
    size_t n = fk_encode_frame(type, seq, payload, length, frame, sizeof frame);
    reply_length = 0;
    for (size_t i = 0; i < n; i++) {
        size_t r = fk_core_feed(core, frame[i], now, reply, sizeof reply);
        if (r) reply_length = r;
    }
}

static uint8_t reply_type(void) { return reply_length ? reply[3] : 0; }
static uint8_t reply_error(void) { return reply[FK_HEADER_SIZE + 3]; }
static uint8_t reply_flags(void) { return reply[FK_HEADER_SIZE + 2]; }

static void put16(uint8_t *p, uint16_t v) { p[0] = (uint8_t)v; p[1] = (uint8_t)(v >> 8); }

static void limits(fk_core_t *core, uint8_t ch, uint16_t lo, uint16_t hi, uint16_t mid,
                   uint16_t slew, uint32_t now) {
    uint8_t p[10] = {ch, 1};
    put16(p + 2, lo); put16(p + 4, hi); put16(p + 6, mid); put16(p + 8, slew);
    send(core, FK_MSG_SET_LIMITS, 100, p, sizeof p, now);
}

static void pulse(fk_core_t *core, uint8_t ch, uint16_t us, uint16_t seq, uint32_t now) {
    uint8_t p[4] = {ch, 1};
    put16(p + 2, us);
    send(core, FK_MSG_SET_PULSES, seq, p, sizeof p, now);
}

static void run(fk_core_t *core, uint32_t from, uint32_t to) {
    for (uint32_t t = from; t != to; t++) fk_core_tick(core, t + 1);
}

static void test_crc(void) {
    CHECK(fk_crc16((const uint8_t *)"123456789", 9) == 0x29B1);
    CHECK(fk_crc16(NULL, 0) == 0xFFFF);
}

static void test_hello(void) {
    fk_core_t core;
    fk_core_init(&core, 0, FK_DEFAULT_CHANNELS);
    send(&core, FK_MSG_HELLO, 7, NULL, 0, 0);
    CHECK(reply_type() == FK_MSG_HELLO_REPLY);
    CHECK(reply[4] == 7 && reply[5] == 0);
    CHECK(reply[FK_HEADER_SIZE] == FK_PROTOCOL_VERSION);
    CHECK(reply[FK_HEADER_SIZE + 1] == FK_DEFAULT_CHANNELS);
    CHECK(fk_crc16(reply + 2, reply_length - 4) ==
          (uint16_t)(reply[reply_length - 2] | (reply[reply_length - 1] << 8)));
}

static void test_needs_limits_then_clamps_and_slews(void) {
    fk_core_t core;
    fk_core_init(&core, 0, FK_DEFAULT_CHANNELS);
    pulse(&core, 3, 1500, 1, 0);
    CHECK(reply_type() == FK_MSG_STATUS && reply_error() == FK_ERR_NO_LIMITS);
    CHECK(fk_core_output_us(&core, 3) == 0);
    limits(&core, 3, 1200, 1800, 1500, 1000, 0);
    CHECK(reply_error() == FK_ERR_NONE && (reply_flags() & FK_FLAG_LIMITS));
    CHECK(fk_core_output_us(&core, 3) == 0); /* no pulse until commanded */
    pulse(&core, 3, 2500, 2, 0);             /* beyond max: clamped to 1800 */
    CHECK(reply_error() == FK_ERR_NONE && (reply_flags() & FK_FLAG_CLAMPED));
    CHECK(core.clamped == 1 && core.target_us[3] == 1800);
    CHECK(fk_core_output_us(&core, 3) == 1500); /* starts at neutral */
    run(&core, 0, 100);                          /* 100 ms at 1000 us/s */
    CHECK(fk_core_output_us(&core, 3) == 1600);
    unsigned highest = 0;
    for (uint32_t t = 100; t < 1000; t++) {
        if (t % 50 == 0) pulse(&core, 3, 2600, (uint16_t)t, t);
        fk_core_tick(&core, t + 1);
        if (fk_core_output_us(&core, 3) > highest) highest = fk_core_output_us(&core, 3);
    }
    CHECK(highest == 1800);
    pulse(&core, 3, 100, 3, 1000); /* below min: clamped to 1200 */
    CHECK(core.target_us[3] == 1200);
}

static void test_watchdog_eases_to_neutral(void) {
    fk_core_t core;
    fk_core_init(&core, 0, FK_DEFAULT_CHANNELS);
    uint8_t cfg[4];
    put16(cfg, 100); put16(cfg + 2, 500);
    send(&core, FK_MSG_CONFIG, 1, cfg, 4, 0);
    CHECK(reply_error() == FK_ERR_NONE && core.watchdog_ms == 100);
    limits(&core, 0, 1000, 2000, 1500, 0, 0); /* no slew limit */
    pulse(&core, 0, 2000, 2, 0);
    fk_core_tick(&core, 1);
    CHECK(fk_core_output_us(&core, 0) == 2000);
    run(&core, 1, 100);
    CHECK(!(core.flags & FK_FLAG_WATCHDOG));
    run(&core, 100, 102);
    CHECK(core.flags & FK_FLAG_WATCHDOG);
    /* ease: full range (1000 us) in 500 ms = 2 us/ms */
    run(&core, 102, 202);
    unsigned out = fk_core_output_us(&core, 0);
    CHECK(out >= 1790 && out <= 1810);
    run(&core, 202, 600);
    CHECK(fk_core_output_us(&core, 0) == 1500);
    pulse(&core, 0, 1600, 3, 600); /* a new command clears the watchdog */
    CHECK(!(reply_flags() & FK_FLAG_WATCHDOG));
    run(&core, 600, 650);
    send(&core, FK_MSG_HEARTBEAT, 4, NULL, 0, 650);
    CHECK(reply_error() == FK_ERR_NONE);
    run(&core, 650, 740);
    CHECK(!(core.flags & FK_FLAG_WATCHDOG)); /* the heartbeat at 650 kept it alive */
    CHECK(fk_core_output_us(&core, 0) == 1600);
}

static void test_estop_latches_and_holds(void) {
    fk_core_t core;
    fk_core_init(&core, 0, FK_DEFAULT_CHANNELS);
    limits(&core, 5, 1000, 2000, 1500, 500, 0);
    pulse(&core, 5, 2000, 1, 0);
    run(&core, 0, 200); /* 1500 -> 1600 */
    CHECK(fk_core_output_us(&core, 5) == 1600);
    uint8_t on = 1, off = 0;
    send(&core, FK_MSG_ESTOP, 2, &on, 1, 200);
    CHECK(reply_flags() & FK_FLAG_ESTOP);
    run(&core, 200, 2000); /* eases back to neutral and holds it, no watchdog */
    CHECK(fk_core_output_us(&core, 5) == 1500);
    CHECK(!(core.flags & FK_FLAG_WATCHDOG));
    pulse(&core, 5, 1000, 3, 2000);
    CHECK(reply_error() == FK_ERR_ESTOP);
    run(&core, 2000, 2100);
    CHECK(fk_core_output_us(&core, 5) == 1500);
    send(&core, FK_MSG_ESTOP, 4, &off, 1, 2100);
    CHECK(!(reply_flags() & FK_FLAG_ESTOP));
    pulse(&core, 5, 1600, 5, 2100);
    run(&core, 2100, 2300);
    CHECK(fk_core_output_us(&core, 5) == 1600);
}

static void test_bad_frames(void) {
    fk_core_t core;
    fk_core_init(&core, 0, FK_DEFAULT_CHANNELS);
    uint8_t frame[FK_MAX_FRAME];
    /* corrupt CRC: counted, not answered */
    size_t n = fk_encode_frame(FK_MSG_HELLO, 1, NULL, 0, frame, sizeof frame);
    frame[n - 1] ^= 0x55;
    size_t answered = 0;
    for (size_t i = 0; i < n; i++) answered += fk_core_feed(&core, frame[i], 0, reply, sizeof reply);
    CHECK(answered == 0 && core.crc_errors == 1);
    /* garbage before a good frame, including a stray sync byte */
    const uint8_t junk[] = {0x00, 0xFA, 0x12, 0xFA, 0xFA, 0x99};
    for (size_t i = 0; i < sizeof junk; i++) fk_core_feed(&core, junk[i], 0, reply, sizeof reply);
    send(&core, FK_MSG_HELLO, 2, NULL, 0, 0);
    CHECK(reply_type() == FK_MSG_HELLO_REPLY);
    /* wrong version: refused at the header */
    n = fk_encode_frame(FK_MSG_HELLO, 3, NULL, 0, frame, sizeof frame);
    frame[2] = 9;
    reply_length = 0;
    for (size_t i = 0; i < n; i++) {
        size_t r = fk_core_feed(&core, frame[i], 0, reply, sizeof reply);
        if (r) reply_length = r;
    }
    CHECK(reply_type() == FK_MSG_STATUS && reply_error() == FK_ERR_VERSION);
    /* impossible length: refused at the header, then the next frame parses */
    const uint8_t big[] = {0xFA, 0xCE, 1, FK_MSG_SET_PULSES, 0, 0, 0xFF, 0x7F};
    for (size_t i = 0; i < sizeof big; i++) fk_core_feed(&core, big[i], 0, reply, sizeof reply);
    CHECK(core.last_error == FK_ERR_LENGTH);
    send(&core, FK_MSG_STATUS_REQUEST, 4, NULL, 0, 0);
    CHECK(reply_type() == FK_MSG_STATUS && reply_error() == FK_ERR_NONE && reply[4] == 4);
    /* unknown type, bad channel, bad limits, bad config, wrong payload length */
    send(&core, 0x42, 5, NULL, 0, 0);
    CHECK(reply_error() == FK_ERR_TYPE);
    CHECK(reply[4] == 5 && reply[FK_HEADER_SIZE] == 4); /* echoes seq 5, last accepted 4 */
    limits(&core, 31, 1000, 2000, 1500, 0, 0); /* the last of 32 channels */
    uint8_t p[6] = {31, 2};
    send(&core, FK_MSG_SET_PULSES, 6, p, 6, 0);
    CHECK(reply_error() == FK_ERR_CHANNEL);
    limits(&core, 0, 300, 2000, 1500, 0, 0);
    CHECK(reply_error() == FK_ERR_LIMITS && !core.configured[0]);
    limits(&core, 0, 1600, 2000, 1500, 0, 0);
    CHECK(reply_error() == FK_ERR_LIMITS);
    uint8_t cfg[4] = {5, 0, 0, 0};
    send(&core, FK_MSG_CONFIG, 7, cfg, 4, 0);
    CHECK(reply_error() == FK_ERR_LIMITS && core.watchdog_ms == FK_DEFAULT_WATCHDOG_MS);
    uint8_t q[3] = {0, 1, 0};
    send(&core, FK_MSG_SET_PULSES, 8, q, 3, 0);
    CHECK(reply_error() == FK_ERR_LENGTH);
    CHECK(core.rejected == 8); /* version, length and the six above */
}

static void test_time_wraps(void) {
    fk_core_t core;
    uint32_t start = 0xFFFFFF00u;
    fk_core_init(&core, start, FK_DEFAULT_CHANNELS);
    limits(&core, 1, 1000, 2000, 1500, 1000, start);
    pulse(&core, 1, 2000, 1, start);
    for (uint32_t t = start; t != start + 200u; t++) fk_core_tick(&core, t + 1);
    CHECK(fk_core_output_us(&core, 1) == 1700);
    CHECK(!(core.flags & FK_FLAG_WATCHDOG) || (uint32_t)(core.now_ms - core.last_command_ms) > 250);
}

static void test_zero_means_unchanged(void) {
    fk_core_t core;
    fk_core_init(&core, 0, FK_DEFAULT_CHANNELS);
    limits(&core, 0, 1000, 2000, 1500, 0, 0);
    limits(&core, 2, 1000, 2000, 1500, 0, 0);
    uint8_t p[8] = {0, 3};
    put16(p + 2, 1900); put16(p + 4, 0); put16(p + 6, 1100);
    send(&core, FK_MSG_SET_PULSES, 1, p, 8, 0); /* channel 1 has no limits but gets 0 */
    CHECK(reply_error() == FK_ERR_NONE);
    fk_core_tick(&core, 1);
    CHECK(fk_core_output_us(&core, 0) == 1900 && fk_core_output_us(&core, 1) == 0 &&
          fk_core_output_us(&core, 2) == 1100);
}

static void test_channel_count(void) {
    fk_core_t core;
    fk_core_init(&core, 0, 48); /* three boards */
    send(&core, FK_MSG_HELLO, 1, NULL, 0, 0);
    CHECK(reply[FK_HEADER_SIZE + 1] == 48);
    limits(&core, 40, 1000, 2000, 1500, 0, 0);
    CHECK(reply_error() == FK_ERR_NONE);
    limits(&core, 48, 1000, 2000, 1500, 0, 0);
    CHECK(reply_error() == FK_ERR_CHANNEL);
    fk_core_init(&core, 0, 32);
    limits(&core, 40, 1000, 2000, 1500, 0, 0);
    CHECK(reply_error() == FK_ERR_CHANNEL);
    CHECK(fk_core_output_us(&core, 40) == 0);
    fk_core_init(&core, 0, 200); /* clamped to the maximum */
    CHECK(core.channels == FK_MAX_CHANNELS);
}

static void test_device_estop(void) {
    fk_core_t core;
    fk_core_init(&core, 0, FK_DEFAULT_CHANNELS);
    limits(&core, 4, 1000, 2000, 1500, 0, 0);
    pulse(&core, 4, 1900, 1, 0);
    run(&core, 0, 10);
    CHECK(fk_core_output_us(&core, 4) == 1900);
    fk_core_estop(&core); /* the button */
    run(&core, 10, 2000);
    CHECK(fk_core_output_us(&core, 4) == 1500 && (core.flags & FK_FLAG_ESTOP));
    pulse(&core, 4, 1900, 2, 2000);
    CHECK(reply_error() == FK_ERR_ESTOP);
    uint8_t off = 0;
    send(&core, FK_MSG_ESTOP, 3, &off, 1, 2000);
    CHECK(!(core.flags & FK_FLAG_ESTOP));
}

/* Feed bytes one by one at time now; returns every reply byte they produced. */
static size_t feed_all(fk_core_t *core, const uint8_t *data, size_t n, uint32_t now,
                       uint8_t *out, size_t cap) {
    size_t total = 0;
    for (size_t i = 0; i < n; i++) {
        uint8_t r[FK_MAX_FRAME];
        size_t k = fk_core_feed(core, data[i], now, r, sizeof r);
        if (total + k <= cap) memcpy(out + total, r, k);
        total += k;
    }
    return total;
}

static void test_resync_inside_a_dropped_frame(void) {
    fk_core_t core;
    fk_core_init(&core, 0, FK_DEFAULT_CHANNELS);
    uint8_t out[4 * FK_MAX_FRAME], hello[16];
    size_t h = fk_encode_frame(FK_MSG_HELLO, 5, NULL, 0, hello, sizeof hello);
    /* a stray header claiming 200 bytes, then five HELLOs (50 bytes): the claimed frame ends
     * with a bad CRC, and the HELLOs inside it are found again and answered */
    const uint8_t stray[] = {0xFA, 0xCE, 1, FK_MSG_SET_PULSES, 0, 0, 200, 0};
    size_t got = feed_all(&core, stray, sizeof stray, 0, out, sizeof out);
    for (int i = 0; i < 5; i++) got += feed_all(&core, hello, h, 0, out + got, sizeof out - got);
    CHECK(got == 0); /* still inside the claimed frame: nothing can be known yet */
    uint8_t filler[FK_MAX_FRAME];
    memset(filler, 0, sizeof filler);
    got = feed_all(&core, filler, FK_HEADER_SIZE + 200 + FK_CRC_SIZE - sizeof stray - 5 * h, 0,
                   out, sizeof out);
    CHECK(core.crc_errors == 1);
    CHECK(got == 5 * (FK_HEADER_SIZE + 9 + FK_CRC_SIZE)); /* five HELLO_REPLYs */
    CHECK(got >= 4 && out[3] == FK_MSG_HELLO_REPLY && out[4] == 5);
    /* a bad version inside which a frame starts: refused, then the frame is found */
    uint8_t frame[FK_MAX_FRAME];
    size_t n = fk_encode_frame(FK_MSG_HELLO, 6, NULL, 0, frame, sizeof frame);
    const uint8_t bad[] = {0xFA, 0xCE, 9, 0xFA, 0xCE};
    uint8_t joined[64];
    memcpy(joined, bad, sizeof bad);
    memcpy(joined + sizeof bad, frame + 2, n - 2); /* the HELLO's sync is the bad header's tail */
    got = feed_all(&core, joined, sizeof bad + n - 2, 0, out, sizeof out);
    CHECK(got == (FK_HEADER_SIZE + 16 + FK_CRC_SIZE) + (FK_HEADER_SIZE + 9 + FK_CRC_SIZE));
    CHECK(out[3] == FK_MSG_STATUS && out[FK_HEADER_SIZE + 3] == FK_ERR_VERSION);
    CHECK(out[FK_HEADER_SIZE + 16 + FK_CRC_SIZE + 3] == FK_MSG_HELLO_REPLY);
}

static void test_a_frame_left_unfinished_is_dropped(void) {
    fk_core_t core;
    fk_core_init(&core, 0, FK_DEFAULT_CHANNELS);
    uint8_t out[2 * FK_MAX_FRAME], hello[16];
    size_t h = fk_encode_frame(FK_MSG_HELLO, 7, NULL, 0, hello, sizeof hello);
    /* half a header before a reconnect, then a HELLO after a pause: answered at once */
    const uint8_t half[] = {0xFA, 0xCE, 1, FK_MSG_SET_PULSES, 0, 0, 200};
    feed_all(&core, half, sizeof half, 1000, out, sizeof out);
    size_t got = feed_all(&core, hello, h, 1000 + FK_FRAME_GAP_MS + 1, out, sizeof out);
    CHECK(got == FK_HEADER_SIZE + 9 + FK_CRC_SIZE && out[3] == FK_MSG_HELLO_REPLY);
    /* bytes of one frame that arrive within the gap still make the frame */
    for (size_t i = 0; i < h; i++) {
        got = fk_core_feed(&core, hello[i], 5000 + (uint32_t)i * FK_FRAME_GAP_MS, out, sizeof out);
    }
    CHECK(got == FK_HEADER_SIZE + 9 + FK_CRC_SIZE);
}

static void test_pulse_ticks_stay_within_the_limits(void) {
    /* the ESP32's PCA9685: 27 MHz, 50 Hz -> prescale 131, one tick 4.889 us */
    const uint32_t osc = 27000000u;
    const uint8_t prescale = 131;
    const double tick = 1e6 * (prescale + 1) / osc;
    const uint16_t lows[] = {400, 1000, 1200, 1389, 2500};
    const uint16_t highs[] = {410, 1003, 1800, 1390, 2600};
    for (size_t k = 0; k < sizeof lows / sizeof lows[0]; k++) {
        for (uint16_t us = lows[k]; us <= highs[k]; us++) {
            uint16_t t = fk_pulse_ticks(us, lows[k], highs[k], osc, prescale);
            double emitted = t * tick;
            if (t == 0) {
                CHECK(highs[k] - lows[k] < tick); /* only when no tick lies within */
                continue;
            }
            CHECK(emitted >= lows[k] && emitted <= highs[k]);
            CHECK(emitted > us - tick && emitted < us + tick);
        }
    }
    CHECK(fk_pulse_ticks(1389, 1389, 1390, osc, prescale) == 0); /* 284.1-284.3 ticks: none */
    CHECK(fk_pulse_ticks(0, 400, 2600, osc, prescale) == 0);
    CHECK(fk_pulse_ticks(1500, 400, 2600, osc, prescale) == 307); /* 306.8 -> 307 */
    /* through the core: a channel at its minimum emits a tick at or above it */
    fk_core_t core;
    fk_core_init(&core, 0, FK_DEFAULT_CHANNELS);
    limits(&core, 2, 1000, 2000, 1000, 0, 0);
    pulse(&core, 2, 1000, 1, 0);
    run(&core, 0, 10);
    CHECK(fk_core_output_us(&core, 2) == 1000);
    CHECK(fk_core_output_ticks(&core, 2, osc, prescale) * tick >= 1000.0);
    CHECK(fk_core_output_ticks(&core, 3, osc, prescale) == 0); /* never configured */
}

int main(void) {
    test_crc();
    test_hello();
    test_needs_limits_then_clamps_and_slews();
    test_watchdog_eases_to_neutral();
    test_estop_latches_and_holds();
    test_bad_frames();
    test_time_wraps();
    test_zero_means_unchanged();
    test_channel_count();
    test_device_estop();
    test_resync_inside_a_dropped_frame();
    test_a_frame_left_unfinished_is_dropped();
    test_pulse_ticks_stay_within_the_limits();
    if (failures) {
        fprintf(stderr, "%d of %d checks failed\n", failures, checks);
        return 1;
    }
    printf("all %d checks passed\n", checks);
    return 0;
}
