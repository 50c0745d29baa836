/*
 * Runs firmware/esp32/facekit_servo.ino on the host against stand-in Arduino libraries
 * (host/arduino/): setup(), frames through Serial, loop() with a fake millis(), and checks
 * what reaches the PCA9685 pins. Built and run by tests/test_firmware.py.
 */
#include <stdio.h>

#include "Arduino.h"
#include "Wire.h"

uint32_t host_millis = 0;
int host_pin_level[64] = {0};
int host_pin_mode[64] = {0};
HostSerial Serial;
HostWire Wire;

#include "../esp32/facekit_servo.ino"

static int failures = 0;
#define CHECK(cond)                                                             \
    do {                                                                        \
        if (!(cond)) {                                                          \
            failures++;                                                         \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
        }                                                                       \
    } while (0)

/* The pin emits the pulse nearest to us that lies within [lo, hi] (one tick: about 4.9 us). */
static bool emits(unsigned board, unsigned pin, double us, double lo = 400, double hi = 2600) {
    double pulse = boards[board].pulse_us(pin), tick = boards[board].tick_us();
    return pulse >= lo && pulse <= hi && pulse > us - tick && pulse < us + tick;
}

static void put16(uint8_t *p, uint16_t v) { p[0] = (uint8_t)v; p[1] = (uint8_t)(v >> 8); }

static void send(uint8_t type, uint16_t seq, const uint8_t *payload, uint16_t length) {
    uint8_t frame[FK_MAX_FRAME];
    size_t n = fk_encode_frame(type, seq, payload, length, frame, sizeof frame);
    for (size_t i = 0; i < n; i++) Serial.input.push_back(frame[i]);
}

static void run_ms(uint32_t ms) {
    for (uint32_t i = 0; i < ms; i++) {
        host_millis++;
        loop();
    }
}

int main() {
    setup();
    CHECK(Serial.baud == 115200 && Wire.started);
    for (unsigned b = 0; b < BOARD_COUNT; b++) {
        CHECK(boards[b].begun && boards[b].frequency == 50.0f);
        for (int pin = 0; pin < 16; pin++) CHECK(boards[b].pins[pin].off); /* all off at boot */
    }

    send(FK_MSG_HELLO, 1, NULL, 0);
    run_ms(1);
    CHECK(Serial.output.size() == FK_HEADER_SIZE + 9 + FK_CRC_SIZE);
    CHECK(Serial.output[3] == FK_MSG_HELLO_REPLY && Serial.output[FK_HEADER_SIZE + 1] == 32);
    Serial.output.clear();

    /* limits for channel 0 (board 0 pin 0) and 17 (board 1 pin 1), then pulses beyond them */
    uint8_t limits[2 + 8];
    limits[0] = 0;
    limits[1] = 1;
    put16(limits + 2, 1200); put16(limits + 4, 1800); put16(limits + 6, 1500); put16(limits + 8, 0);
    send(FK_MSG_SET_LIMITS, 2, limits, sizeof limits);
    limits[0] = 17;
    send(FK_MSG_SET_LIMITS, 3, limits, sizeof limits);
    uint8_t pulses[2 + 2 * 18] = {0, 18};
    put16(pulses + 2, 2400);            /* channel 0: beyond max */
    put16(pulses + 2 + 2 * 17, 1000);   /* channel 17: below min */
    send(FK_MSG_SET_PULSES, 4, pulses, sizeof pulses);
    run_ms(20);
    CHECK(emits(0, 0, 1800, 1200, 1800));
    CHECK(emits(1, 1, 1200, 1200, 1800)); /* 1200 us is 245.5 ticks: 246 */
    CHECK(boards[0].pins[1].off); /* never configured: still off */
    size_t statuses = Serial.output.size() / (FK_HEADER_SIZE + 16 + FK_CRC_SIZE);
    CHECK(statuses == 3);

    /* pins are rewritten only when the pulse changes */
    int writes = boards[0].pins[0].writes;
    run_ms(50);
    CHECK(boards[0].pins[0].writes == writes);

    /* the host goes quiet: the watchdog eases back to neutral */
    run_ms(3000);
    CHECK(emits(0, 0, 1500));
    CHECK(emits(1, 1, 1500));

#if FACEKIT_ESTOP_PIN >= 0
    /* the normally-closed e-stop button opens: latched, pulses refused, neutral held */
    CHECK(host_pin_mode[FACEKIT_ESTOP_PIN] == INPUT_PULLUP);
    put16(pulses + 2, 1700);
    send(FK_MSG_SET_PULSES, 5, pulses, sizeof pulses);
    run_ms(100);
    CHECK(emits(0, 0, 1700));
    host_pin_level[FACEKIT_ESTOP_PIN] = HIGH;
    run_ms(1000);
    CHECK(emits(0, 0, 1500));
    Serial.output.clear();
    send(FK_MSG_SET_PULSES, 6, pulses, sizeof pulses);
    run_ms(1);
    CHECK(Serial.output.size() > FK_HEADER_SIZE + 3 && Serial.output[FK_HEADER_SIZE + 3] == FK_ERR_ESTOP);
    /* the host's release does not take while the button is still open */
    uint8_t release = 0;
    send(FK_MSG_ESTOP, 7, &release, 1);
    send(FK_MSG_SET_PULSES, 8, pulses, sizeof pulses);
    run_ms(100);
    CHECK(emits(0, 0, 1500));
    /* button closed again, then released by the host: motion resumes */
    host_pin_level[FACEKIT_ESTOP_PIN] = LOW;
    send(FK_MSG_ESTOP, 9, &release, 1);
    send(FK_MSG_SET_PULSES, 10, pulses, sizeof pulses);
    run_ms(100);
    CHECK(emits(0, 0, 1700));
#endif

    if (failures) {
        fprintf(stderr, "%d checks failed\n", failures);
        return 1;
    }
    printf("sketch ok\n");
    return 0;
}
