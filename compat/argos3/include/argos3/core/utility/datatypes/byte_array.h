#pragma once
// CByteArray: a growable array of bytes (range-and-bearing payloads, messages). The stream
// operators append at the end and extract from the front; multi-byte integers travel in
// network (big-endian) order.
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

#include <argos3/core/utility/datatypes/datatypes.h>

namespace argos {

class CByteArray {
 public:
  CByteArray() = default;
  explicit CByteArray(size_t un_size, UInt8 un_value = 0) : m_vecBuffer(un_size, un_value) {}
  CByteArray(const UInt8* pun_buffer, size_t un_size) : m_vecBuffer(pun_buffer, pun_buffer + un_size) {}

  size_t Size() const { return m_vecBuffer.size(); }
  bool Empty() const { return m_vecBuffer.empty(); }
  void Resize(size_t un_size, UInt8 un_value = 0) { m_vecBuffer.resize(un_size, un_value); }
  void Clear() { m_vecBuffer.clear(); }
  // Every byte set to 0, the size kept.
  void Zero() { std::memset(m_vecBuffer.data(), 0, m_vecBuffer.size()); }
  const UInt8* ToCArray() const { return m_vecBuffer.data(); }
  UInt8* ToCArray() { return m_vecBuffer.data(); }

  // Bounds-checked (CARGoSException beyond the end).
  UInt8& operator[](size_t un_index);
  const UInt8& operator[](size_t un_index) const;

  bool operator==(const CByteArray& c) const { return m_vecBuffer == c.m_vecBuffer; }
  bool operator!=(const CByteArray& c) const { return m_vecBuffer != c.m_vecBuffer; }

  CByteArray& AddBuffer(const UInt8* pun_buffer, size_t un_size) {
    m_vecBuffer.insert(m_vecBuffer.end(), pun_buffer, pun_buffer + un_size);
    return *this;
  }
  // Copies un_size bytes from the front into pun_buffer and removes them.
  CByteArray& FetchBuffer(UInt8* pun_buffer, size_t un_size);

  CByteArray& operator<<(UInt8 un_value);
  CByteArray& operator>>(UInt8& un_value);
  CByteArray& operator<<(SInt8 n_value);
  CByteArray& operator>>(SInt8& n_value);
  CByteArray& operator<<(UInt16 un_value);
  CByteArray& operator>>(UInt16& un_value);
  CByteArray& operator<<(SInt16 n_value);
  CByteArray& operator>>(SInt16& n_value);
  CByteArray& operator<<(UInt32 un_value);
  CByteArray& operator>>(UInt32& un_value);
  CByteArray& operator<<(SInt32 n_value);
  CByteArray& operator>>(SInt32& n_value);
  CByteArray& operator<<(UInt64 un_value);
  CByteArray& operator>>(UInt64& un_value);
  CByteArray& operator<<(SInt64 n_value);
  CByteArray& operator>>(SInt64& n_value);
  CByteArray& operator<<(unsigned long un_value) { return *this << static_cast<UInt64>(un_value); }
  CByteArray& operator>>(unsigned long& un_value) {
    UInt64 v;
    *this >> v;
    un_value = static_cast<unsigned long>(v);
    return *this;
  }
  CByteArray& operator<<(signed long n_value) { return *this << static_cast<SInt64>(n_value); }
  CByteArray& operator>>(signed long& n_value) {
    SInt64 v;
    *this >> v;
    n_value = static_cast<signed long>(v);
    return *this;
  }
  // A Real as its 64-bit IEEE 754 pattern.
  CByteArray& operator<<(Real f_value);
  CByteArray& operator>>(Real& f_value);
  // A string as its characters and a terminating 0.
  CByteArray& operator<<(const std::string& str_value);
  CByteArray& operator>>(std::string& str_value);
  CByteArray& operator<<(const CByteArray& c_byte_array) {
    return AddBuffer(c_byte_array.ToCArray(), c_byte_array.Size());
  }

  friend std::ostream& operator<<(std::ostream& c_os, const CByteArray& c);

 private:
  template <typename T>
  void Append(T value);
  template <typename T>
  void Extract(T& value);
  std::vector<UInt8> m_vecBuffer;
};

}  // namespace argos
