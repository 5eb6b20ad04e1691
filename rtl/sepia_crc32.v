`default_nettype none
// sepia_crc32: one step of the standard CRC-32 (zlib's crc32(): reflected polynomial
// 0xEDB88320) over a DataWidth-bit word taken least significant bit first, which is the
// word's bytes least significant first (golden/sepia_packet.h). Purely combinational: crc_o
// is the register value after the word; start from 32'hFFFFFFFF and invert at the end.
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

  integer i;
  always @(*) begin
    crc_o = crc_i;
    for (i = 0; i < DataWidth; i = i + 1) begin
      crc_o = (crc_o >> 1) ^ ((crc_o[0] ^ data_i[i]) ? 32'hEDB88320 : 32'h0);
    end
  end
endmodule
`default_nettype wire
