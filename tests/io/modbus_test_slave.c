// SPDX-License-Identifier: GPL-3.0-or-later
/* A Modbus RTU slave that is not HydroCast's own, for the client tests:
 * libmodbus on one end of a pseudo-terminal pair, serving known values.
 *
 *   modbus_test_slave DEVICE SLAVE_ID BAUD
 *   modbus_test_slave tcp PORT SLAVE_ID     (Modbus TCP on 127.0.0.1:PORT, one client at a time)
 *
 * Holding registers 0..9: five float32, low word first (the layout of
 * resources/modbus/generic-daq.json): 150.5, 12.25, 6.5, 40.125, 87.5.
 * Input registers 100..112 (tests/io/data/mixed-types.json):
 *   100-101 counter, uint32, low word first; +1 for every request served
 *   102     epoch, uint16 = 3
 *   103-104 int32, high word first = 123456
 *   105-106 int32, low word first = -98765
 *   107     uint16 = 54321
 *   108     int16 = -1234
 *   109-110 float32, high word first = 123.456f
 *   111-112 uint32, high word first = counter * 10
 * Floats are encoded here bit by bit, not with modbus_set_float_abcd() and
 * friends: libmodbus 3.1.6 (Debian 12) swaps the bytes inside each register
 * in those on little-endian hosts, so its "abcd" is the wire's BADC.
 * Runs until SIGTERM (default action: the process ends at once, even inside
 * modbus_receive(), which retries on EINTR). */
#include <errno.h>
#include <modbus/modbus.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void set_u32(uint16_t* r, uint32_t v, int high_first) {
  r[high_first ? 0 : 1] = (uint16_t)(v >> 16);
  r[high_first ? 1 : 0] = (uint16_t)(v & 0xFFFF);
}

static void set_f32(uint16_t* r, float f, int high_first) {
  uint32_t bits;
  memcpy(&bits, &f, sizeof bits);
  set_u32(r, bits, high_first);
}

int main(int argc, char** argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: modbus_test_slave DEVICE SLAVE_ID BAUD | tcp PORT SLAVE_ID\n");
    return 2;
  }
  const int tcp = strcmp(argv[1], "tcp") == 0;
  modbus_t* ctx =
      tcp ? modbus_new_tcp("127.0.0.1", atoi(argv[2])) : modbus_new_rtu(argv[1], atoi(argv[3]), 'N', 8, 1);
  if (!ctx) {
    fprintf(stderr, "modbus_new: %s\n", modbus_strerror(errno));
    return 1;
  }
  modbus_set_slave(ctx, atoi(tcp ? argv[3] : argv[2]));
  int server = -1;
  if (tcp) {
    server = modbus_tcp_listen(ctx, 1);
    if (server < 0) {
      fprintf(stderr, "modbus_tcp_listen %s: %s\n", argv[2], modbus_strerror(errno));
      return 1;
    }
    fprintf(stderr, "modbus_test_slave: unit %s on 127.0.0.1:%s\n", argv[3], argv[2]);
    modbus_tcp_accept(ctx, &server);
  } else if (modbus_connect(ctx) != 0) {
    fprintf(stderr, "modbus_connect %s: %s\n", argv[1], modbus_strerror(errno));
    return 1;
  }
  modbus_mapping_t* m = modbus_mapping_new(0, 0, 16, 120);
  const float generic[5] = {150.5f, 12.25f, 6.5f, 40.125f, 87.5f};
  for (int i = 0; i < 5; ++i) set_f32(m->tab_registers + 2 * i, generic[i], 0);
  uint16_t* in = m->tab_input_registers;
  uint32_t counter = 0;
  in[102] = 3;
  set_u32(in + 103, (uint32_t)123456, 1);
  set_u32(in + 105, (uint32_t)(int32_t)-98765, 0);
  in[107] = 54321;
  in[108] = (uint16_t)(int16_t)-1234;
  set_f32(in + 109, 123.456f, 1);
  uint8_t query[MODBUS_TCP_MAX_ADU_LENGTH];
  if (!tcp) fprintf(stderr, "modbus_test_slave: slave %s on %s\n", argv[2], argv[1]);
  for (;;) {
    const int rc = modbus_receive(ctx, query);
    if (rc > 0) {
      set_u32(in + 100, counter, 0);
      set_u32(in + 111, counter * 10u, 1);
      ++counter;
      modbus_reply(ctx, query, rc, m);
    } else if (tcp && rc < 0) {
      modbus_close(ctx);  // the client went away: wait for the next one
      modbus_tcp_accept(ctx, &server);
    } else if (rc < 0 && errno != EMBBADCRC && errno != EMBBADSLAVE) {
      modbus_flush(ctx);
    }
  }
}
