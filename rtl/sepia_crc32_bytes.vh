// The CRC-32 step's byte-wise form for Verilated models (sepia_crc32.v says why), written
// as a function so that a clocked block can take the step itself: included, inside a
// module body, by sepia_crc32 (its Verilated form) and by the receiver's and transmitter's
// next-state blocks, which Verilated models evaluate only at the clock edge (sepia_edge.vh).
// Every form is held to zlib's crc32 through sepia_crc32 (tests/test_rtl_crc32.cpp) and
// through every Verilated test of the link.
//   sepia_crc32_bytes(c, d, n): the register c after the n low bytes of d, least
//   significant first (eight bit-steps of c with data byte b equal
//   (c >> 8) ^ SepiaCrcTable[c[7:0] ^ b]). Four bytes at a time where four remain
//   ("slicing by 4": x = c ^ the four bytes, then SepiaCrcTable3[x[7:0]] ^
//   SepiaCrcTable2[x[15:8]] ^ SepiaCrcTable1[x[23:16]] ^ SepiaCrcTable[x[31:24]], where
//   SepiaCrcTableK is the byte table followed by K steps of zero bytes): four independent
//   lookups instead of four in a chain, about half the instructions of the byte-wise steps
//   in a Verilated model (bench/README.md, "Profile of the board top", 2026-12-22 11:00).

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
// Entry v of `prev` followed by one byte step with a zero data byte.
function automatic [32*256-1:0] sepia_crc32_next_table(input [32*256-1:0] prev,
                                                       input [32*256-1:0] bytes);
  integer v;
  reg [31:0] t;
  begin
    for (v = 0; v < 256; v = v + 1) begin
      t = prev[32*v +: 32];
      sepia_crc32_next_table[32*v +: 32] = (t >> 8) ^ bytes[32*t[7:0] +: 32];
    end
  end
endfunction
localparam [32*256-1:0] SepiaCrcTable = sepia_crc32_byte_table(32'hEDB88320);
localparam [32*256-1:0] SepiaCrcTable1 = sepia_crc32_next_table(SepiaCrcTable, SepiaCrcTable);
localparam [32*256-1:0] SepiaCrcTable2 = sepia_crc32_next_table(SepiaCrcTable1, SepiaCrcTable);
localparam [32*256-1:0] SepiaCrcTable3 = sepia_crc32_next_table(SepiaCrcTable2, SepiaCrcTable);

function automatic [31:0] sepia_crc32_bytes(input [31:0] c, input [63:0] d, input integer n);
  integer i;
  reg [31:0] x;
  reg [7:0] idx;
  begin
    sepia_crc32_bytes = c;
    for (i = 0; i < 8; i = i + 1) begin
      if (i % 4 == 0 && i + 4 <= n) begin  // bytes i .. i + 3
        x = sepia_crc32_bytes ^ d[8*i +: 32];
        sepia_crc32_bytes = SepiaCrcTable3[32*x[7:0] +: 32] ^ SepiaCrcTable2[32*x[15:8] +: 32] ^
                            SepiaCrcTable1[32*x[23:16] +: 32] ^ SepiaCrcTable[32*x[31:24] +: 32];
      end else if (i >= n / 4 * 4 && i < n) begin  // the last n % 4 bytes, one at a time
        idx = sepia_crc32_bytes[7:0] ^ d[8*i +: 8];
        sepia_crc32_bytes = (sepia_crc32_bytes >> 8) ^ SepiaCrcTable[32*idx +: 32];
      end
    end
  end
endfunction
