`default_nettype none
// sepia_crc32: one step of the standard CRC-32 (zlib's crc32(): reflected polynomial
// 0xEDB88320) over a DataWidth-bit word taken least significant bit first, which is the
// word's bytes least significant first (golden/sepia_packet.h). Purely combinational: crc_o
// is the register value after the word; start from 32'hFFFFFFFF and invert at the end.
//
// Two forms of the same function. Synthesis and the formal proofs (yosys: formal.crc_*)
// read the bit-serial loop. A Verilated model (the VERILATOR macro, which verilator defines)
// takes the classic byte-wise form instead: eight bit-steps on register c with data byte b
// equal (c >> 8) ^ Table[c[7:0] ^ b], the table made at elaboration by the same bit-serial
// loop. Why: Verilator evaluates this step on every eval (the receiver's hangs off the link
// input), and unrolled bit by bit it was about a quarter of the over build's instructions a
// cycle (bench/README.md, "Profile of the board top"); as a table it is four loads a 32-bit
// word (the function in sepia_crc32_bytes.vh, which the receiver and transmitter also call
// from their clocked next-state blocks). yosys is not given the table: elaborating its 8192-bit constant and the indexed
// selects into it took over 5 minutes and 7 GB in yosys 0.23 (formal.crc_linear). The
// table form is held to zlib's crc32 at every width (tests/test_rtl_crc32.cpp), and through
// it every Verilated test of the link; the loop is what the proofs are about.
module sepia_crc32 #(
  parameter integer DataWidth = 32  // word width in bits, 8..64, a multiple of 8
) (
  input  wire [31:0]          crc_i,
  input  wire [DataWidth-1:0] data_i,
  output reg  [31:0]          crc_o
);
  // Parameter checks: a bad value stops verilator and yosys at elaboration (rtl/README.md).
  if (DataWidth < 8 || DataWidth > 64 || DataWidth % 8 != 0) begin : g_check_data_width
    $error("sepia_crc32: DataWidth must be a multiple of 8 in 8..64");
  end

`ifdef VERILATOR
`include "sepia_crc32_bytes.vh"
  reg [63:0] data64;
  always @(*) begin
    data64 = 64'd0;
    data64[DataWidth-1:0] = data_i;
    crc_o = sepia_crc32_bytes(crc_i, data64, DataWidth / 8);
  end
`else
  integer i;
  always @(*) begin
    crc_o = crc_i;
    for (i = 0; i < DataWidth; i = i + 1) begin
      crc_o = (crc_o >> 1) ^ ((crc_o[0] ^ data_i[i]) ? 32'hEDB88320 : 32'h0);
    end
  end
`endif
endmodule
`default_nettype wire
