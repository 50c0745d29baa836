/*
 * facekit servo board: ESP32 + two (up to four) PCA9685 16-channel PWM boards.
 *
 * Wiring: PCA9685 #0 at I2C address 0x40 (channels 0-15), #1 at 0x41 (A0 bridged,
 * channels 16-31), and for a bigger robot #2 at 0x42 (32-47) and #3 at 0x43 (48-63): set
 * BOARD_COUNT to match (the spec's `servo.board` numbers the boards the same way). SDA = GPIO21, SCL = GPIO22, servo power from a separate 5-6 V supply
 * (common ground with the ESP32). USB serial at 115200 baud to the host running
 * `facekit play --backend serial --port ...`.
 *
 * Everything protocol-related (framing, CRC, limits, clamping, slew, watchdog, e-stop) is in
 * protocol_core.c, which the facekit test suite compiles and tests on the host; this sketch
 * only moves bytes and pulses. Outputs stay off until the host has sent calibrated limits.
 * See docs/protocol.md.
 *
 * Library: "Adafruit PWM Servo Driver Library" (>= 2.4). Pulses are written as whole timer
 * ticks that the core has clamped within each channel's limits (fk_core_output_ticks): the
 * library's writeMicroseconds truncates to a tick, up to one tick (about 4.9 us) below a limit.
 */
#include <Adafruit_PWMServoDriver.h>
#include <Wire.h>

#include "protocol_core.h"

static const uint32_t BAUD_RATE = 115200;
static const unsigned BOARD_COUNT = 2;
static const uint8_t BOARD_ADDRESSES[4] = {0x40, 0x41, 0x42, 0x43};
static const float SERVO_FREQUENCY_HZ = 50.0f;
/* Measure each board's oscillator once (see the Adafruit examples) for accurate pulses. */
static const uint32_t OSCILLATOR_HZ = 27000000;
static const uint32_t OUTPUT_PERIOD_MS = 5; /* refresh the PCA9685 outputs at 200 Hz */

/*
 * Optional hardware e-stop: a normally-closed button between this GPIO and ground (so a
 * broken wire stops the robot too). Open = e-stop latched; the host's release (ESTOP 0) only
 * takes once the button is closed again. -1 disables it.
 */
#ifndef FACEKIT_ESTOP_PIN
#define FACEKIT_ESTOP_PIN -1
#endif
static const int ESTOP_PIN = FACEKIT_ESTOP_PIN;

static Adafruit_PWMServoDriver boards[4] = {
    Adafruit_PWMServoDriver(BOARD_ADDRESSES[0]),
    Adafruit_PWMServoDriver(BOARD_ADDRESSES[1]),
    Adafruit_PWMServoDriver(BOARD_ADDRESSES[2]),
    Adafruit_PWMServoDriver(BOARD_ADDRESSES[3]),
};

static fk_core_t core;
static uint8_t reply[FK_MAX_FRAME];
static uint16_t emitted[FK_MAX_CHANNELS]; /* ticks, 0 = off */
static uint8_t prescale = 0;               /* the boards' PCA9685 prescale (read back) */
static uint32_t last_output_ms = 0;

static void emit(unsigned channel, uint16_t ticks) {
    Adafruit_PWMServoDriver &board = boards[channel / 16];
    uint8_t pin = channel % 16;
    if (ticks == 0) {
        board.setPWM(pin, 0, 4096); /* fully off: the servo is not driven */
    } else {
        board.setPWM(pin, 0, ticks);
    }
}

void setup() {
    Serial.begin(BAUD_RATE);
    Wire.begin();
    Wire.setClock(400000);
    for (unsigned b = 0; b < BOARD_COUNT; b++) {
        boards[b].begin();
        boards[b].setOscillatorFrequency(OSCILLATOR_HZ);
        boards[b].setPWMFreq(SERVO_FREQUENCY_HZ);
    }
    prescale = boards[0].readPrescale(); /* the same oscillator setting on every board */
    if (ESTOP_PIN >= 0) {
        pinMode(ESTOP_PIN, INPUT_PULLUP);
    }
    fk_core_init(&core, millis(), (uint8_t)(16 * BOARD_COUNT));
    for (unsigned channel = 0; channel < 16 * BOARD_COUNT; channel++) {
        emitted[channel] = 0;
        emit(channel, 0);
    }
}

void loop() {
    while (Serial.available() > 0) {
        size_t n = fk_core_feed(&core, (uint8_t)Serial.read(), millis(), reply, sizeof reply);
        if (n > 0) {
            Serial.write(reply, n);
        }
    }
    if (ESTOP_PIN >= 0 && digitalRead(ESTOP_PIN) == HIGH) {
        fk_core_estop(&core); /* re-latched on every loop while the button is open */
    }
    uint32_t now = millis();
    fk_core_tick(&core, now);
    if (now - last_output_ms >= OUTPUT_PERIOD_MS) {
        last_output_ms = now;
        for (unsigned channel = 0; channel < 16 * BOARD_COUNT; channel++) {
            uint16_t ticks = fk_core_output_ticks(&core, channel, OSCILLATOR_HZ, prescale);
            if (ticks != emitted[channel]) {
                emit(channel, ticks);
                emitted[channel] = ticks;
            }
        }
    }
}
