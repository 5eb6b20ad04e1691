// The board's contract with its host and its neighbours, written once: the CSR map, the
// opcodes, the packet's magic and version, and the field widths. Every module that uses
// one of them includes this file; the C++ side names the same values (drivers/board_driver.h
// csr::, golden/golden_blend.h BlendOp, golden/sepia_packet.h) and
// tests/test_rtl_contract.cpp parses this file and fails when the two disagree, or when a
// define here has no C++ counterpart in the test's table.
// One `define a line, `define NAME VALUE, VALUE a plain decimal or a sized literal (8'd3,
// 8'h5E): the test's parser reads no other form.
`ifndef SEPIA_DEFS_VH
`define SEPIA_DEFS_VH

// ---- field widths (bits) ----
`define SEPIA_CSR_ADDR_W 8   // CSR word address
`define SEPIA_CSR_DATA_W 32  // CSR word
`define SEPIA_OP_W 5         // operator code (golden::BlendOp)
`define SEPIA_NODE_W 8       // node id, next hop, packet source / destination
`define SEPIA_FRAME_W 32     // frame id
`define SEPIA_TILE_W 16      // tile id, tile count, tile ids
`define SEPIA_LEN_W 16       // pixels a tile (packet length field, TILE_WORDS)
`define SEPIA_CREDIT_W 4     // transmitter credits (STATUS[7:4])
`define SEPIA_SEQ_W 8        // packet sequence number (header word 1 [31:24])
`define SEPIA_WIRE_FRAME_W 24 // frame id bits a packet carries (header word 1 [23:0])

// ---- CSR word addresses (rtl/sepia_csr.v) ----
`define SEPIA_CSR_CTRL 0
`define SEPIA_CSR_OP 1
`define SEPIA_CSR_NODE 2
`define SEPIA_CSR_FRAME 3
`define SEPIA_CSR_TILE_WORDS 4
`define SEPIA_CSR_TILE_IDS 5
`define SEPIA_CSR_TILE_COUNT 6
`define SEPIA_CSR_STATUS 7
// the status counters, 32 bits each, wrapping, in this order from SEPIA_CSR_NET_IN
`define SEPIA_CSR_NET_IN 8
`define SEPIA_CSR_TILES_OUT 9
`define SEPIA_CSR_CRC_ERRORS 10
`define SEPIA_CSR_HEADER_ERRORS 11
`define SEPIA_CSR_LENGTH_ERRORS 12
`define SEPIA_CSR_OVERFLOWS 13
`define SEPIA_CSR_RX_DROPS 14
`define SEPIA_CSR_STALE 15
`define SEPIA_CSR_NET_BAD 16
`define SEPIA_CSR_LOCAL_BAD 17
`define SEPIA_CSR_BLENDED 18
`define SEPIA_CSR_PASS_NET 19
`define SEPIA_CSR_PASS_LOCAL 20
`define SEPIA_CSR_TX_STALL_CYCLES 21
`define SEPIA_CSR_CREDIT_WAIT_CYCLES 22
`define SEPIA_CSR_CYCLES 23
`define SEPIA_CSR_FRAMES_DONE 24
`define SEPIA_CSR_ACKS_SENT 25
`define SEPIA_CSR_NACKS_SENT 26
`define SEPIA_CSR_DUPLICATES 27
`define SEPIA_CSR_COUNTERS 20  // SEPIA_CSR_NET_IN .. SEPIA_CSR_DUPLICATES

// ---- CSR fields: bit positions ----
`define SEPIA_CTRL_START_BIT 0     // CTRL: start the configured frame
`define SEPIA_CTRL_NET_END_BIT 1   // CTRL: no more network tiles this frame
`define SEPIA_CTRL_CLEAR_BIT 2     // CTRL: clear the status counters
`define SEPIA_OP_FRONT_BIT 8       // OP: [SEPIA_OP_W-1:0] operator, this bit local in front
`define SEPIA_NODE_HOP_LSB 8       // NODE: [7:0] node id, [15:8] next hop
`define SEPIA_COUNT_LOCAL_LSB 16   // TILE_COUNT: [15:0] network tiles, [31:16] local tiles
`define SEPIA_STATUS_ACTIVE_BIT 0  // STATUS: frame active
`define SEPIA_STATUS_DONE_BIT 1    // STATUS: frame done
`define SEPIA_STATUS_CREDITS_LSB 4 // STATUS: [7:4] transmitter credits

// ---- operators (golden::BlendOp) ----
`define SEPIA_OP_CLEAR 5'd0
`define SEPIA_OP_SRC 5'd1
`define SEPIA_OP_DST 5'd2
`define SEPIA_OP_OVER 5'd3
`define SEPIA_OP_OVER_REVERSE 5'd4
`define SEPIA_OP_IN 5'd5
`define SEPIA_OP_IN_REVERSE 5'd6
`define SEPIA_OP_OUT 5'd7
`define SEPIA_OP_OUT_REVERSE 5'd8
`define SEPIA_OP_ATOP 5'd9
`define SEPIA_OP_ATOP_REVERSE 5'd10
`define SEPIA_OP_XOR 5'd11
`define SEPIA_OP_ADD 5'd12
`define SEPIA_OP_SATURATE 5'd13
`define SEPIA_OP_MAX 5'd14
`define SEPIA_OP_MIN 5'd15
`define SEPIA_OP_DEPTH 5'd16
`define SEPIA_OP_COUNT 17

// ---- packet (golden/sepia_packet.h) ----
`define SEPIA_PKT_MAGIC 8'h5E
`define SEPIA_PKT_VERSION 8'h02
`define SEPIA_PKT_HEADER_WORDS 3

`endif
