// The CRC-32 step's byte-wise form for Verilated models (sepia_crc32.v says why), written
// as a function so that a clocked block can take the step itself: included, inside a
// module body, by sepia_crc32 (its Verilated form) and by the receiver's and transmitter's
// next-state blocks, which Verilated models evaluate only at the clock edge (sepia_edge.vh).
// Every form is held to zlib's crc32 through sepia_crc32 (tests/test_rtl_crc32.cpp) and
// through every Verilated test of the link.
//   sepia_crc32_bytes(c, d, n): the register c after the n low bytes of d, least
//   significant first (eight bit-steps of c with data byte b equal
//   (c >> 8) ^ SepiaCrcTable[c[7:0] ^ b]).

// Entry v: eight bit-steps of the register v with zero data.
function automatic [32*256-1:0] sepia_crc32_byte_table(input [31:0] poly);
  integer v, k;
  reg [31:0] t;
  begin
    sepia_crc32_byte_table = {(32 * 256){1'b0}};
    for (v = 0; v < 256; v = v + 1) begin
      t = v;
      for (k = 0; k < 8; k = k + 1) t = (t >> 1) ^ (t[0] ? poly : 32'h0);
      sepia_crc32_byte_table[32*v +: 32] = t;
    end
  end
endfunction
localparam [32*256-1:0] SepiaCrcTable = sepia_crc32_byte_table(32'hEDB88320);

function automatic [31:0] sepia_crc32_bytes(input [31:0] c, input [63:0] d, input integer n);
  integer i;
  reg [7:0] idx;
  begin
    sepia_crc32_bytes = c;
    for (i = 0; i < 8; i = i + 1) begin
      if (i < n) begin
        idx = sepia_crc32_bytes[7:0] ^ d[8*i +: 8];
        sepia_crc32_bytes = (sepia_crc32_bytes >> 8) ^ SepiaCrcTable[32*idx +: 32];
      end
    end
  end
endfunction
