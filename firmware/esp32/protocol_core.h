/*
 * facekit servo protocol core: portable C99, no allocation, no platform calls.
 *
 * The same file runs on the ESP32 (facekit_servo.ino) and on the host, where the test suite
 * compiles it with gcc, so host and device cannot disagree about the protocol. See
 * docs/protocol.md for the byte layout; facekit/io/protocol.py is the host side.
 *
 * The device feeds every received byte to fk_core_feed() and calls fk_core_tick() often
 * (every few milliseconds); fk_core_output_us() gives the pulse each channel should emit now.
 * The core clamps every target to the channel's calibrated limits, limits the slew rate,
 * eases to neutral when the host goes quiet (watchdog) and latches an e-stop (which eases to
 * neutral and holds it, refusing pulses, until released).
 */
#ifndef FACEKIT_PROTOCOL_CORE_H
#define FACEKIT_PROTOCOL_CORE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FK_SYNC0 0xFAu
#define FK_SYNC1 0xCEu
#define FK_PROTOCOL_VERSION 1u
#define FK_FIRMWARE_MAJOR 1u
#define FK_FIRMWARE_MINOR 0u

#define FK_MAX_CHANNELS 64u /* up to four PCA9685 boards of 16 */
#define FK_DEFAULT_CHANNELS 32u /* two boards */
#define FK_MAX_PAYLOAD 200u
#define FK_HEADER_SIZE 8u /* sync0 sync1 version type seq(2) length(2) */
#define FK_CRC_SIZE 2u
#define FK_MAX_FRAME (FK_HEADER_SIZE + FK_MAX_PAYLOAD + FK_CRC_SIZE)

/* Absolute pulse envelope [us]: nothing outside it is ever emitted, limits or not. These and
 * FK_MAX_CHANNELS are facekit/spec/servo.py's PULSE_FLOOR_US, PULSE_CEILING_US and MAX_CHANNELS
 * (tests/test_servo.py compares them). */
#define FK_PULSE_FLOOR_US 400u
#define FK_PULSE_CEILING_US 2600u

/* A frame whose next byte does not come within this is dropped [ms] (a 210-byte frame takes
 * 18 ms at 115200 baud, sent in one write). */
#define FK_FRAME_GAP_MS 50u
#define FK_DEFAULT_WATCHDOG_MS 250u
#define FK_DEFAULT_EASE_MS 1000u

/* Message types, host -> device. */
enum {
    FK_MSG_HELLO = 0x01,
    FK_MSG_SET_PULSES = 0x02,
    FK_MSG_HEARTBEAT = 0x03,
    FK_MSG_SET_LIMITS = 0x04,
    FK_MSG_ESTOP = 0x05,
    FK_MSG_CONFIG = 0x06,
    FK_MSG_STATUS_REQUEST = 0x07
};

/* Message types, device -> host. */
enum { FK_MSG_HELLO_REPLY = 0x81, FK_MSG_STATUS = 0x82 };

/* Status flags. */
enum {
    FK_FLAG_WATCHDOG = 0x01, /* host went quiet; easing to / holding neutral */
    FK_FLAG_ESTOP = 0x02,    /* e-stop latched: easing to / holding neutral, pulses refused */
    FK_FLAG_LIMITS = 0x04,   /* at least one channel has limits (outputs may be on) */
    FK_FLAG_CLAMPED = 0x08   /* the last SET_PULSES had a value clamped to its limits */
};

/* Why the last frame was refused (status field last_error). */
enum {
    FK_ERR_NONE = 0,
    FK_ERR_CRC = 1,
    FK_ERR_VERSION = 2,
    FK_ERR_LENGTH = 3,
    FK_ERR_TYPE = 4,
    FK_ERR_CHANNEL = 5,
    FK_ERR_NO_LIMITS = 6,
    FK_ERR_ESTOP = 7,
    FK_ERR_LIMITS = 8
};

typedef struct {
    uint16_t min_us;
    uint16_t max_us;
    uint16_t neutral_us;
    uint16_t slew_us_per_s; /* 0: no slew limit (the watchdog's ease still applies) */
} fk_limits_t;

typedef struct {
    /* frame parser */
    uint8_t state;
    uint16_t position;
    uint16_t payload_length;
    uint8_t frame[FK_MAX_FRAME];

    /* channels */
    fk_limits_t limits[FK_MAX_CHANNELS];
    uint8_t configured[FK_MAX_CHANNELS];
    uint8_t active[FK_MAX_CHANNELS];   /* emitting pulses */
    uint16_t target_us[FK_MAX_CHANNELS];
    int32_t position_ns[FK_MAX_CHANNELS]; /* current output [1e-3 us] */

    uint8_t channels; /* channels this device drives (16 per board) */

    /* timing */
    uint32_t now_ms;
    uint32_t last_byte_ms;
    uint32_t last_tick_ms;
    uint32_t last_command_ms;
    uint16_t watchdog_ms;
    uint16_t ease_ms;

    /* state and counters reported in STATUS */
    uint8_t flags;
    uint8_t last_error;
    uint16_t ack_seq;
    uint16_t crc_errors;
    uint16_t rejected;
    uint16_t clamped;
    uint16_t frames_ok;
} fk_core_t;

/* CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection, no final xor. */
uint16_t fk_crc16(const uint8_t *data, size_t length);

/* Encode one frame into out (capacity cap); returns its length or 0 if it does not fit. */
size_t fk_encode_frame(uint8_t type, uint16_t seq, const uint8_t *payload, uint16_t length,
                       uint8_t *out, size_t cap);

/* channels: how many this device drives, 1..FK_MAX_CHANNELS (16 per PCA9685 board). */
void fk_core_init(fk_core_t *core, uint32_t now_ms, uint8_t channels);

/*
 * Feed one received byte. When it completes a frame that needs an answer, the reply frame is
 * written to reply (capacity cap, at least FK_MAX_FRAME) and its length returned; else 0.
 * A frame dropped for a bad header or CRC is searched again from its second byte for a frame
 * inside it (whose replies follow each other in reply, as many as fit); a partial frame is
 * dropped when its next byte comes more than FK_FRAME_GAP_MS later.
 */
size_t fk_core_feed(fk_core_t *core, uint8_t byte, uint32_t now_ms, uint8_t *reply, size_t cap);

/* Latch the e-stop from the device side (a physical button); only the host's ESTOP 0 frame
 * releases it. Idempotent: call it on every loop while the button is pressed. */
void fk_core_estop(fk_core_t *core);

/* Advance time: slew every active channel toward its target; watchdog and e-stop ease. */
void fk_core_tick(fk_core_t *core, uint32_t now_ms);

/* The pulse channel should emit now [us], or 0 for "no pulse" (not configured yet). */
uint16_t fk_core_output_us(const fk_core_t *core, unsigned channel);

/*
 * A pulse as whole PCA9685 timer ticks, one tick being (prescale + 1) / oscillator_hz seconds
 * (the board's prescale register and its oscillator): the nearest tick, then clamped to the
 * ticks that lie within [min_us, max_us] (exact integer arithmetic), so the conversion never
 * steps outside the limits. 0 for no pulse, and where no tick lies within the limits.
 */
uint16_t fk_pulse_ticks(uint16_t pulse_us, uint16_t min_us, uint16_t max_us,
                        uint32_t oscillator_hz, uint8_t prescale);

/* fk_core_output_us as ticks within the channel's limits and the pulse envelope; 0: off. */
uint16_t fk_core_output_ticks(const fk_core_t *core, unsigned channel, uint32_t oscillator_hz,
                              uint8_t prescale);

/* Build a STATUS frame answering frame seq into out; returns its length. */
size_t fk_core_status_frame(const fk_core_t *core, uint16_t seq, uint8_t *out, size_t cap);

#ifdef __cplusplus
}
#endif

#endif /* FACEKIT_PROTOCOL_CORE_H */
