/*
 * Host stand-in for the Adafruit PCA9685 library: records what each pin was told, with the
 * library's own arithmetic (setPWMFreq's prescale, writeMicroseconds' truncation to ticks), so
 * the host test sees the pulse a real board would emit.
 */
#ifndef FACEKIT_HOST_ADAFRUIT_PWM_H
#define FACEKIT_HOST_ADAFRUIT_PWM_H

#include <stdint.h>

struct HostPin {
    int ticks = -1;   /* last setPWM off count, -1 never or fully off */
    bool off = false; /* last command was "fully off" */
    int writes = 0;
};

class Adafruit_PWMServoDriver {
  public:
    explicit Adafruit_PWMServoDriver(uint8_t address) : address(address) {}
    void begin() { begun = true; }
    void setOscillatorFrequency(uint32_t hz) { oscillator = hz; }
    void setPWMFreq(float hz) { /* as the library: prescale = osc / (4096 f) + 0.5 - 1 */
        frequency = hz;
        float value = ((float)oscillator / (hz * 4096.0f)) + 0.5f - 1.0f;
        if (value < 3) value = 3;
        if (value > 255) value = 255;
        prescale = (uint8_t)value;
    }
    uint8_t readPrescale() { return prescale; }
    void setPWM(uint8_t pin, uint16_t on, uint16_t off_value) {
        pins[pin].off = (on == 0 && off_value == 4096);
        pins[pin].ticks = pins[pin].off ? -1 : (int)off_value;
        pins[pin].writes++;
    }
    void writeMicroseconds(uint8_t pin, uint16_t us) { /* as the library: truncated ticks */
        double pulse_length = 1000000.0 * (prescale + 1) / oscillator;
        setPWM(pin, 0, (uint16_t)(us / pulse_length));
    }
    /* The pulse the pin emits [us], -1 when off or never set. */
    double pulse_us(uint8_t pin) const {
        if (pins[pin].ticks < 0) return -1;
        return pins[pin].ticks * 1000000.0 * (prescale + 1) / oscillator;
    }
    double tick_us() const { return 1000000.0 * (prescale + 1) / oscillator; }
    uint8_t address;
    bool begun = false;
    uint32_t oscillator = 0;
    float frequency = 0;
    uint8_t prescale = 0;
    HostPin pins[16];
};

#endif
