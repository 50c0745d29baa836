/* Host stand-in for the Adafruit PCA9685 library: records what each pin was told. */
#ifndef FACEKIT_HOST_ADAFRUIT_PWM_H
#define FACEKIT_HOST_ADAFRUIT_PWM_H

#include <stdint.h>

struct HostPin {
    int microseconds = -1; /* last writeMicroseconds, -1 never */
    bool off = false;      /* last command was "fully off" */
    int writes = 0;
};

class Adafruit_PWMServoDriver {
  public:
    explicit Adafruit_PWMServoDriver(uint8_t address) : address(address) {}
    void begin() { begun = true; }
    void setOscillatorFrequency(uint32_t hz) { oscillator = hz; }
    void setPWMFreq(float hz) { frequency = hz; }
    void setPWM(uint8_t pin, uint16_t on, uint16_t off_value) {
        pins[pin].off = (on == 0 && off_value == 4096);
        pins[pin].microseconds = -1;
        pins[pin].writes++;
    }
    void writeMicroseconds(uint8_t pin, uint16_t us) {
        pins[pin].off = false;
        pins[pin].microseconds = us;
        pins[pin].writes++;
    }
    uint8_t address;
    bool begun = false;
    uint32_t oscillator = 0;
    float frequency = 0;
    HostPin pins[16];
};

#endif
