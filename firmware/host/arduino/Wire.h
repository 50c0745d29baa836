/* Host stand-in for the Arduino Wire (I2C) library. */
#ifndef FACEKIT_HOST_WIRE_H
#define FACEKIT_HOST_WIRE_H

#include <stdint.h>

class HostWire {
  public:
    uint32_t clock = 0;
    bool started = false;
    void begin() { started = true; }
    void setClock(uint32_t hz) { clock = hz; }
};

extern HostWire Wire;

#endif
