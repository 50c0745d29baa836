/* Host stand-in for the Arduino core, just enough to compile and run facekit_servo.ino. */
#ifndef FACEKIT_HOST_ARDUINO_H
#define FACEKIT_HOST_ARDUINO_H

#include <stddef.h>
#include <stdint.h>

#include <deque>
#include <vector>

extern uint32_t host_millis;
inline uint32_t millis() { return host_millis; }

#define LOW 0
#define HIGH 1
#define INPUT_PULLUP 2
extern int host_pin_level[64];
extern int host_pin_mode[64];
inline void pinMode(int pin, int mode) { host_pin_mode[pin] = mode; }
inline int digitalRead(int pin) { return host_pin_level[pin]; }

class HostSerial {
  public:
    std::deque<uint8_t> input;
    std::vector<uint8_t> output;
    uint32_t baud = 0;
    void begin(uint32_t rate) { baud = rate; }
    int available() { return (int)input.size(); }
    int read() {
        if (input.empty()) return -1;
        uint8_t byte = input.front();
        input.pop_front();
        return byte;
    }
    size_t write(const uint8_t *data, size_t length) {
        output.insert(output.end(), data, data + length);
        return length;
    }
};

extern HostSerial Serial;

#endif
